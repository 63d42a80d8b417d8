// The library including its own headers is fine.
#pragma once

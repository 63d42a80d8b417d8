// A custom heap for every CPU allocation a context makes.
#pragma once

#include <cstddef>

namespace hbao {

// Either both functions are set or neither (then the library uses operator new/delete).
// Setting only one is refused with Status::NullArgument.
struct CustomHeap {
    void* (*allocate)(size_t bytes, size_t alignment, void* user) = nullptr;
    void (*deallocate)(void* pointer, void* user) = nullptr;
    void* user = nullptr;
};

}  // namespace hbao

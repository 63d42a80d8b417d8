# Courtyard: the generator's output is checked in (helper adds tests here).

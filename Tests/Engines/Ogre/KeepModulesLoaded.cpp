// Linked into the OGRE programs of the sanitizer build only: dlclose keeps every library loaded.
// OGRE unloads its render system plugin when the Root goes, and libglvnd its GLX vendor library;
// what those libraries still held in their globals is then reachable from nowhere, and
// LeakSanitizer reports it as leaked from an "<unknown module>" (two 56-byte blocks per Root,
// measured). With the libraries kept, the same run reports no leak at all, so every leak it does
// report is a real one. The executable's definition takes the place of libc's for every library.
extern "C" int dlclose(void*) {
    return 0;
}

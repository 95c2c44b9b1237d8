// Linked into the window and the GUI tests of an ASan build only (sinergia_keep_modules_loaded in
// cmake/SinergiaSanitize.cmake). Qt and the GL library dlclose plugins and drivers (Mesa's) before
// the process exits; blocks those modules allocated and still reference from their own data then
// look unreachable, and LeakSanitizer reports them with frames in "<unknown module>" that neither
// a reader nor a suppression can place (112 bytes in two blocks, in every run that opened a 3-D
// view). This definition interposes the C library's dlclose for the whole process (the executable
// exports it), so every module stays loaded until exit: those blocks stay reachable, and a real
// leak through a module is reported with the module's name. Unloading nothing is what a process
// about to exit may do.
extern "C" int dlclose(void*)
{
    return 0;
}

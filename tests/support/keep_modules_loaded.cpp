// Linked into the GUI tests of an ASan build only. Qt and the GL library dlclose plugins and
// drivers (Mesa's) before the process exits; a leak whose allocation stack runs through such a
// module is then reported with frames in "<unknown module>", which neither a reader nor a
// suppression can place. This definition interposes the C library's dlclose for the whole
// process (the executable exports it), so every module stays loaded until exit and leak reports
// name it. Unloading nothing is what a process that is about to exit may do.
extern "C" int dlclose(void*)
{
    return 0;
}

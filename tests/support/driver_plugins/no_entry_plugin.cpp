// A shared object that is no driver plugin (it exports no teleop_driver_entry).
extern "C" int teleop_something_else() { return 1; }

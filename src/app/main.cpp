// ibdem: the command-line program. Its grammar and its exit codes live in the app library
// (app/command_line.hpp, app/exit_codes.hpp: a stable interface, scripts depend on it).
#include "app/command_line.hpp"

int main(int argc, char** argv) { return ibdem::app::run_program(argc, argv); }

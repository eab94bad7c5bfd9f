#pragma once
// Every `armd <name>` subcommand has this shape: the arguments after its name in, an exit status
// out. main.cpp lists them; adding one is a line there.
#include <span>
#include <string_view>

namespace armd::app {

using Args = std::span<const std::string_view>;
using SubcommandFn = int (*)(Args args);

int run_fk(Args args);
int run_ik(Args args);
int run_statics(Args args);
int run_workspace(Args args);
int run_serve(Args args);
int run_token(Args args);
int run_firmware(Args args);
int run_doctor(Args args);
int run_program(Args args);
int run_fleet(Args args);

}  // namespace armd::app

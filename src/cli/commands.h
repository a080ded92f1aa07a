// The commands of waterpaint-cli, one function each. They throw UsageError or InputError
// (cli/command_line.h); main() turns those into exit codes and messages.
#pragma once

#include "cli/command_line.h"
#include "model/document.h"
#include "render/water_renderer.h"

#include <string>
#include <vector>

namespace wp::cli {

struct Command {
  const char* name;
  const char* synopsis;  // the arguments, for the usage text
  int (*run)(const std::vector<std::string>& args);
};

// Every command, in the order the usage text lists them.
const std::vector<Command>& commands();

int runNew(const std::vector<std::string>& args);
int runSimulate(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runSeed(const std::vector<std::string>& args);    // cmd_seed.cpp
int runRender(const std::vector<std::string>& args);  // cmd_render.cpp
int runReplay(const std::vector<std::string>& args);  // cmd_replay.cpp

// Helpers the commands share.
// The painting at `path`; a missing underlay picture (loadDocument) is a warning on stderr,
// or with `--strict` (a flag of every command that reads a painting) wrong input.
Document loadOrThrow(const std::string& path, const CommandLine& cl);
void saveOrThrow(const std::string& path, const Document& document);
// Before drawing `d` (read from `path`): an underlay picture outside the painting's folder
// (underlayOutsideFolder) is left out, with a warning on stderr, unless the command line
// has --allow-outside-pictures (a flag of the commands that draw).
void keepPicturesInside(Document& d, const std::string& path, const CommandLine& cl);
// --cohesion second_action_distance|unbounded (new paintings: the former by default).
Cohesion cohesionOption(const CommandLine& cl);
// --shading auto|cpu|gpu: which renderer backend draws (render, replay's video); Auto when
// not given. Another value is wrong input.
ShadingChoice shadingOption(const CommandLine& cl);
// --threads N|auto: the threads the stepper may use (simulate, replay): from 1 to
// kMaxThreads, or every core the machine has (auto, the default).
unsigned threadsOption(const CommandLine& cl);
// Prints one JSON object on one line to stdout.
void printJsonLine(const std::string& json);

}  // namespace wp::cli

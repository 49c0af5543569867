// Subcommands of the eyetooth executable. Each returns a process exit code:
// 0 success, 1 failure while working, 2 bad usage or bad input.
#pragma once
#include <string>
#include <vector>

namespace eyetooth {

constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

struct Command {
  const char* name;
  const char* summary;
  int (*run)(const std::vector<std::string>& args);
};

int cmdRender(const std::vector<std::string>& args);
int cmdPreset(const std::vector<std::string>& args);
int cmdEdit(const std::vector<std::string>& args);
int cmdTurntable(const std::vector<std::string>& args);  // app/cmd_turntable.cpp
int cmdScene(const std::vector<std::string>& args);      // app/cmd_scene.cpp
int cmdBench(const std::vector<std::string>& args);      // app/cmd_bench.cpp
int cmdMesh(const std::vector<std::string>& args);       // app/cmd_mesh.cpp
int cmdEnv(const std::vector<std::string>& args);        // app/cmd_env.cpp
int cmdBake(const std::vector<std::string>& args);       // app/cmd_bake.cpp
int cmdCompare(const std::vector<std::string>& args);    // app/cmd_compare.cpp
int cmdWarm(const std::vector<std::string>& args);       // app/cmd_warm.cpp

// Prints "eyetooth: <msg>" to stderr.
void printError(const std::string& msg);

}  // namespace eyetooth

#pragma once
#include <CLI/CLI.hpp>
#include <string>

namespace hdmm::app {

struct SelectArgs {
  std::string config;
  std::string catalogue;
  std::string out = "selection";
  bool force = false;
  bool figures = true;
  std::string search;  // "" : the config's selection.search
};
CLI::App* addSelectCommand(CLI::App& app, SelectArgs& args);
int runSelect(const SelectArgs& args);

}  // namespace hdmm::app

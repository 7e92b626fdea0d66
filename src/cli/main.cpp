// ponyx: the command-line tool. Thin: parse arguments, call the library, print.
// Exit status (INTERFACE.md): 0 success, 2 bad input or usage, 1 internal failure.
#include <ponyx/error.hpp>
#include <ponyx/io.hpp>
#include <ponyx/solve.hpp>

#include <CLI/CLI.hpp>

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>

namespace {

std::string read_input(const std::string& path) {
  std::ostringstream ss;
  if (path == "-") {
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ponyx::Input_error("FILE: cannot open '" + path + "'");
  ss << file.rdbuf();
  return ss.str();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ponyx: certified optimal message delivery by robots with different speeds"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ponyx 0.1.0");

  std::string file, method = "auto";
  int bits = 64;
  std::string algebraic = "all";
  CLI::App* solve = app.add_subcommand("solve", "Solve one JSON instance; print the JSON result");
  solve->add_option("FILE", file, "Instance file (JSON), or - for standard input")->required();
  solve->add_option("--method", method, "auto | two-robot | exact | grid | online")
      ->capture_default_str();
  solve->add_option("--bits", bits, "Relative width of every enclosure <= 2^-BITS")
      ->capture_default_str();
  solve->add_option("--algebraic", algebraic,
                    "Defining polynomials for: all values, the parameter only, or none")
      ->check(CLI::IsMember({"all", "parameter", "none"}))
      ->capture_default_str();

  auto is_command = [&app](const std::string& name) {
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; }))
      if (sub->check_name(name)) return true;
    return false;
  };
  if (argc > 1 && argv[1][0] != '-' && !is_command(argv[1])) {
    std::cerr << "ponyx: error: unknown command '" << argv[1] << "' (try ponyx --help)\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    if (solve->parsed()) {
      ponyx::Method m = ponyx::parse_method(method);
      ponyx::Instance instance = ponyx::parse_instance(read_input(file));
      ponyx::Solve_options options;
      options.bits = bits;
      options.algebraic = algebraic == "none"        ? ponyx::Algebraic_output::none
                          : algebraic == "parameter" ? ponyx::Algebraic_output::parameter
                                                     : ponyx::Algebraic_output::all;
      ponyx::Result r = ponyx::solve(instance, m, options);
      std::cout << ponyx::to_json(r) << '\n';
    }
    return 0;
  } catch (const ponyx::Input_error& e) {
    std::cerr << "ponyx: error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "ponyx: internal error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "ponyx: internal error: " << e.what() << '\n';
    return 1;
  }
}

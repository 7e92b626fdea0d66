// SPDX-License-Identifier: LGPL-3.0-or-later
// ponyx merge: the batch outputs of the shards of one input, back in input
// order (docs/cli.md "merge").
#include "cli/cli.hpp"

#include <ponyx/batch.hpp>
#include <ponyx/error.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace ponyx::cli {

Command add_merge(CLI::App& app) {
  struct Flags {
    std::vector<std::string> files;
    std::string out = "-";
    std::size_t lines = 0;
  };
  auto f = std::make_shared<Flags>();
  CLI::App* sub = app.add_subcommand(
      "merge", "Merge the batch outputs of the shards of one input into the output of one unsharded run");
  sub->add_option("FILES", f->files, "Batch outputs of the shards (--shard I/N), any order")->required();
  sub->add_option("-o,--output", f->out, "Merged results file, or - for standard output")->capture_default_str();
  sub->add_option("--lines", f->lines, "Check that the input had this many lines (0: not checked)")
      ->check(ranged(std::size_t{0}, std::size_t{1} << 62))
      ->capture_default_str();
  return {sub, [f] {
            std::vector<std::unique_ptr<std::ifstream>> files;
            std::vector<std::istream*> inputs;
            for (const std::string& name : f->files) {
              std::error_code ec;
              if (std::filesystem::is_directory(name, ec))
                throw Input_error("FILES: '" + name + "' is a directory, not a batch output");
              files.push_back(std::make_unique<std::ifstream>(name, std::ios::binary));
              if (!*files.back()) throw Input_error("FILES: cannot open '" + name + "'");
              inputs.push_back(files.back().get());
            }
            std::ofstream out;
            if (f->out != "-") {
              for (const std::string& name : f->files) {
                std::error_code ec;
                if (std::filesystem::equivalent(name, f->out, ec))
                  throw Input_error("--output: '" + f->out + "' is one of the inputs");
              }
              out.open(f->out, std::ios::binary);
              if (!out) throw Input_error("--output: cannot write '" + f->out + "'");
            }
            std::ios::sync_with_stdio(false);
            try {
              merge_batch_outputs(inputs, f->files, f->out == "-" ? static_cast<std::ostream&>(std::cout) : out,
                                  f->lines);
            } catch (const Output_error& e) {
              if (f->out == "-") throw;
              throw Output_file_error(std::string(e.what()) + " (" + f->out + ")");
            }
          }};
}

}  // namespace ponyx::cli

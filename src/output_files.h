// The output files of one run of the program, written all or none.
//
//   Output_files out;                                  // before the long computation:
//   const std::string csv = out.add(out_path, "-o");   //   checks the place, reserves a temporary
//   const std::string svg = out.add(svg_path, "--svg");
//   ... compute, then write to `csv` and `svg` (the temporaries) ...
//   out.commit();                                      // renames every temporary to its final name
//
// `add` fails at once (CGAL_QD::invalid_argument, exit 5) if the directory of the
// file does not exist, is not a directory or is not writable, if the file is a
// directory or a read-only file, or if two outputs (or an output and an input) are
// the same file. Each output is written to a temporary file in the same directory
// (`.cgal_qd-XXXXXX-<name>`, so that the extension stays that of the final file)
// and renamed at `commit()`, which is atomic per file. If anything fails before or
// during `commit()` — a writer throws, the computation throws, a rename fails — the
// destructor removes every temporary and `commit()` removes the outputs it had
// already renamed: no output of a failed run is left on disk. (A file that existed
// before is replaced only by a successful commit; one that a failed commit had
// already replaced is removed, not restored.)
#ifndef CGAL_QD_SRC_OUTPUT_FILES_H
#define CGAL_QD_SRC_OUTPUT_FILES_H

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace cgal_qd_cli {

class Output_files {
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  /// Removes the temporaries unless `commit()` succeeded.
  ~Output_files();

  /// A file the outputs must not overwrite (the domain, a path being evaluated).
  void add_input(const std::string& path);

  /// Registers `path` (`option` names it in messages, e.g. "--svg"), checks that it
  /// can be written and creates its temporary; returns the temporary's name, to be
  /// written instead of `path`. An empty `path` means "no such output": returns "".
  std::string add(const std::string& path, const std::string& option);

  /// Renames every temporary to its final name; on failure removes them all and
  /// throws CGAL_QD::invalid_argument. Afterwards the set is empty. With `log`,
  /// prints "wrote FILE" there for each output.
  void commit(std::ostream* log = nullptr);

private:
  struct Entry {
    std::string final_name, temporary, option;
  };
  void remove_temporaries() noexcept;

  std::vector<Entry> entries_;
  std::vector<std::string> inputs_;
};

/// Throws CGAL_QD::invalid_argument (exit 5) unless `path` ends in an extension the
/// path writers know (.csv, .geojson, .json, .obj; also .txt, .xyz as CSV).
void check_path_output_format(const std::string& path, const std::string& option);

/// Writes `j` (indented, with a final newline) to `file` (usually a temporary of an
/// Output_files); `shown_name` names it in the message of the CGAL_QD::invalid_argument
/// thrown if writing fails.
void write_json_report(const std::string& file, const std::string& shown_name, const nlohmann::json& j);

} // namespace cgal_qd_cli

#endif

#include "output_files.h"

#include <CGAL_QD/exceptions.h>
#include <CGAL_QD/path_io.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <sys/stat.h>
#include <unistd.h>

namespace cgal_qd_cli {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& option, const std::string& path, const std::string& why) {
  throw CGAL_QD::invalid_argument(option + " '" + path + "': " + why);
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

} // namespace

Output_files::~Output_files() { remove_temporaries(); }

void Output_files::remove_temporaries() noexcept {
  for (const Entry& e : entries_) std::remove(e.temporary.c_str());
  entries_.clear();
}

void Output_files::add_input(const std::string& path) {
  if (!path.empty()) inputs_.push_back(path);
}

std::string Output_files::add(const std::string& path, const std::string& option) {
  if (path.empty()) return "";
  const fs::path p(path);
  const std::string name = p.filename().string();
  if (name.empty() || name == "." || name == "..") fail(option, path, "this names a directory, not a file");
  fs::path dir = p.parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  const fs::file_status ds = fs::status(dir, ec);
  if (!fs::exists(ds)) fail(option, path, "the directory '" + dir.string() + "' does not exist");
  if (!fs::is_directory(ds)) fail(option, path, "'" + dir.string() + "' is not a directory");
  if (fs::is_directory(p, ec)) fail(option, path, "this is a directory");
  if (fs::exists(p, ec) && ::access(path.c_str(), W_OK) != 0)
    fail(option, path, std::string("the file exists and is not writable (") + std::strerror(errno) + ")");
  for (const std::string& in : inputs_)
    if (same_file(p, in)) fail(option, path, "this is an input of the command; it would be overwritten");
  for (const Entry& e : entries_)
    if (same_file(p, e.final_name)) fail(option, path, "the same file is already the output of " + e.option);

  // the temporary: same directory (so that the rename is atomic), same extension
  const std::string suffix = "-" + name;
  std::string tmpl = (dir / (".cgal_qd-XXXXXX" + suffix)).string();
  const int fd = ::mkstemps(tmpl.data(), int(suffix.size()));
  if (fd < 0)
    fail(option, path, "cannot create a file in the directory '" + dir.string() + "' (" + std::strerror(errno) + ")");
  // mkstemps makes the file private (0600); give it the mode the final file would get
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    ::fchmod(fd, st.st_mode & 07777);
  } else {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    ::fchmod(fd, 0666 & ~mask);
  }
  ::close(fd);
  entries_.push_back({path, tmpl, option});
  return tmpl;
}

void Output_files::commit(std::ostream* log) {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    if (std::rename(entries_[i].temporary.c_str(), entries_[i].final_name.c_str()) == 0) continue;
    const std::string why = std::strerror(errno);
    const Entry failed = entries_[i];
    for (std::size_t k = 0; k < i; ++k) std::remove(entries_[k].final_name.c_str());
    entries_.erase(entries_.begin(), entries_.begin() + std::ptrdiff_t(i));
    remove_temporaries();
    fail(failed.option, failed.final_name, "cannot move the finished file into place (" + why +
                                               "); no output of this run was kept");
  }
  if (log)
    for (const Entry& e : entries_) *log << "wrote " << e.final_name << "\n";
  entries_.clear();
}

void check_path_output_format(const std::string& path, const std::string& option) {
  if (path.empty()) return;
  try {
    (void)CGAL_QD::path_format_from_filename(path);
  } catch (const CGAL_QD::Error&) {
    fail(option, path, "cannot write a path in this format (use .csv, .geojson or .obj)");
  }
}

void write_json_report(const std::string& file, const std::string& shown_name, const nlohmann::json& j) {
  std::ofstream os(file);
  if (!os) throw CGAL_QD::invalid_argument("cannot write the report '" + shown_name + "'");
  os << j.dump(2) << "\n";
  os.close();
  if (!os) throw CGAL_QD::invalid_argument("error while writing the report '" + shown_name + "'");
}

} // namespace cgal_qd_cli

#pragma once
// Where Taut's data files are: the QoS file, configs, systems, scenarios and missions. They
// ship in share/taut beside the binaries' bin/ (installed: PREFIX/share/taut; in a build tree:
// build/share/taut, a link to the checkout's deploy/), so nothing depends on where the sources
// were. share/taut is the installed deploy/: a path that begins with deploy/ names a file there.
#include <string>

namespace taut::util {

// The directory of the running binary (from /proc/self/exe; "." if it cannot be read).
std::string exe_dir();
// PREFIX/share/taut for the running binary: exe_dir()/../share/taut (empty if it has none).
std::string data_dir();

// A data file named in a config or on the command line: an absolute path as given; a relative
// one from the working directory, else beside `referrer` (the file that names it, if any), else
// in data_dir(). Throws std::runtime_error naming every place it looked.
std::string find_data_file(const std::string& path, const std::string& referrer = "");

}  // namespace taut::util

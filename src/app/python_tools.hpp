#pragma once
// The bridge to the Python package (python/ibdem, docs/python.md) for the sub-commands that are
// post-processing: `ibdem report RUN` and the ParaView state written with each run. The package
// is found at IBDEM_PYTHON_PATH if set, else at the source tree's python/ this binary was built
// from; the interpreter is IBDEM_PYTHON if set, else Debian's /usr/bin/python3 (whose numpy,
// matplotlib and vtk the package uses).
#include <string>
#include <vector>

namespace ibdem::app {

/// Run `python3 -m ibdem ARGS...` with PYTHONPATH (the package first), IBDEM_EXE (this program)
/// and MPLBACKEND=Agg; its output goes to this process's stdout and stderr unless `quiet`.
/// Returns its exit status, or 127 if it could not be started.
int run_python_module(const std::vector<std::string>& args, bool quiet = false);

/// The folder holding the package (the `ibdem` folder's parent).
std::string python_package_dir();

}  // namespace ibdem::app

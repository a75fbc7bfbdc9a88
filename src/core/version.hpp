#pragma once
// The version of this build: "<project version>+<git describe --always --dirty>" of the tree it
// was built from (cmake/write_version.cmake, regenerated at every build), or the project
// version alone outside a git checkout. Recorded in every checkpoint and provenance.json.
namespace ibdem {
const char* version();
}

// What this build of gsp is: its release and the kernels it was built with,
// for --version and for the provenance every output records.
#pragma once

#include <string>

namespace gsp::studies {

const char* gspVersion();         // the release, e.g. "0.9.0"
const char* kernelsInputsHash();  // the generator's inputs hash of the kernels, "fnv1a64:..."
const char* kernelsGeneratorVersion();
const char* kernelsGinacVersion();

// "gsp <release>\nkernels: <hash> (gsp-generator <version>, GiNaC <version>)"
std::string versionText();

}  // namespace gsp::studies

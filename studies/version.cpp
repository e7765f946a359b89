#include "version.h"

#include <gsp_kernels.h>

namespace gsp::studies {

const char* gspVersion() { return GSP_VERSION; }
const char* kernelsInputsHash() { return gsp::gen::kGeneratorInputsHash; }
const char* kernelsGeneratorVersion() { return gsp::gen::kGeneratorVersion; }
const char* kernelsGinacVersion() { return gsp::gen::kGinacVersion; }

std::string versionText() {
  return std::string("gsp ") + gspVersion() + "\nkernels: " + kernelsInputsHash() + " (gsp-generator " +
         kernelsGeneratorVersion() + ", GiNaC " + kernelsGinacVersion() + ")";
}

}  // namespace gsp::studies

// libFuzzer target: arbitrary bytes as a TIFF file for vtkConfocalStackReader (headers, IFD
// chains, tags, OME-XML/ImageJ descriptions, pixel data through OpenImageIO). See
// docs/hardening.md; run with scripts/fuzz.sh.
#include "FuzzReaderCommon.h"

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  confocalfuzz::Initialize();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  confocalfuzz::ReadAndCheck(confocalfuzz::WriteInput(data, size));
  return 0;
}

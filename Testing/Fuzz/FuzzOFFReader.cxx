// libFuzzer target: vtkQuadMeshOFFReader on arbitrary bytes (see FuzzReader.h for what must hold).
#include "FuzzReader.h"

#include "vtkQuadMeshOFFReader.h"

extern "C" int LLVMFuzzerInitialize(int*, char***)
{
  qlfuzz::silenceVtk();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  return qlfuzz::fuzzReader<vtkQuadMeshOFFReader>(data, size, ".off");
}

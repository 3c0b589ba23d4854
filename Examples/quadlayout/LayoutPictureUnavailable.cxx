// writeLayoutPicture for builds without VTK's rendering modules.
#include "LayoutPicture.h"

namespace qlcli
{

//------------------------------------------------------------------------------
bool writeLayoutPicture(const LayoutPictureContent&, const std::string&, int, int, std::string& why)
{
  why = "this quadlayout was built without VTK's rendering modules";
  return false;
}

} // namespace qlcli

#include "render/figure_font.hpp"

namespace sphwall::render {

// SPHWALL_FIGURE_FONT: the font file, found when the build is configured (render/CMakeLists.txt).
void use_figure_font(vtkTextProperty* text) {
  text->SetFontFamily(VTK_FONT_FILE);
  text->SetFontFile(SPHWALL_FIGURE_FONT);
}

}  // namespace sphwall::render

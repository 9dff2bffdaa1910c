// render/text_style.cpp: font, size and colour of text.
#include "render/text_style.hpp"

#include <filesystem>

#include <vtkTextProperty.h>

namespace bubblebed::render {

namespace {
constexpr const char* kFontFile = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";
}

void style_text(vtkTextProperty* text, int size_px) {
  static const bool have_font = std::filesystem::exists(kFontFile);
  if (have_font) {
    text->SetFontFamily(VTK_FONT_FILE);
    text->SetFontFile(kFontFile);
  } else {
    text->SetFontFamilyToArial();
  }
  text->SetFontSize(size_px);
  text->SetColor(0.1, 0.1, 0.1);
  text->BoldOff();
  text->ItalicOff();
  text->ShadowOff();
}

}  // namespace bubblebed::render

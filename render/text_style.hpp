// render/text_style.hpp: one look for every label, title and tick.
//
// DejaVu Sans when the system has it (Debian's fonts-dejavu-core): VTK's
// embedded Arial draws '[' and ']' as round parentheses, which would turn
// the units "[m/s]" into "(m/s)". The embedded font is the fallback.
#pragma once

class vtkTextProperty;

namespace bubblebed::render {

void style_text(vtkTextProperty* text, int size_px);

}  // namespace bubblebed::render

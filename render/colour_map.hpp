// The colour map of the soil's speed: Turbo (Mikhailov 2019), a rainbow with even lightness
// steps, without its near-black low end so that soil at rest stays apart from the near-black
// wall.
#pragma once

#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>

namespace sphwall::render {

// 256 colours over [0, top] (m/s); speeds above `top` take the last colour.
vtkSmartPointer<vtkLookupTable> speed_colour_map(double top);

}  // namespace sphwall::render

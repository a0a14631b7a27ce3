// Which axis points up: in a picture, or in the program that reads a file.
#pragma once

namespace swept {

/// The world axis that points up. The course's models are drawn y-up;
/// slicers and Blender stand things on a z-up floor.
enum class UpAxis { Y, Z };

}  // namespace swept

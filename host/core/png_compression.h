// The PNG compression setting shared by the manifest ([replay] png_compression), the command
// line (--png-compression) and the encoder (image/png_codec.h), which do not depend on each other.
#pragma once

namespace tamarin {

// "fast", the default: the run-length + Huffman encoder (image/fast_deflate.h), several times
// faster than level 1 for files a little larger. The other settings are zlib's levels 0..9.
inline constexpr int k_png_fast = -1;

}  // namespace tamarin

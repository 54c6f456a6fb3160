// DDS files for tests, written byte by byte (no binary sample is committed): Microsoft's
// DDS_HEADER with an uncompressed 8-bit pixel format given by its masks, or a DX10 header, and
// the caller's texel bytes after it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tamarin::testing {

struct DdsHeader {
    std::uint32_t width = 1, height = 1, depth = 0;  // depth > 0: a volume (DDSD_DEPTH, DDSCAPS2_VOLUME)
    std::uint32_t mip_count = 0;                     // > 0: DDSD_MIPMAPCOUNT
    std::uint32_t bits = 32;
    std::array<std::uint32_t, 4> masks{0x00ff0000u, 0x0000ff00u, 0x000000ffu, 0xff000000u};  // A8R8G8B8: BGRA bytes
    std::uint32_t pixel_flags = 0x41;                // DDPF_RGB | DDPF_ALPHAPIXELS
    std::uint32_t fourcc = 0;                        // with DDPF_FOURCC in pixel_flags
    std::uint32_t caps2 = 0;                         // 0x200 … cube map faces
    std::uint32_t header_size = 124;
    // DX10: a DXGI format (fourcc "DX10" is set), its dimension (3 = 2D, 4 = 3D) and array size.
    std::uint32_t dxgi_format = 0, dx10_dimension = 3, dx10_array_size = 1;
};

inline void put_u32(std::string& out, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xffu);
}

inline std::uint32_t fourcc_of(const char* code) {
    return static_cast<std::uint32_t>(static_cast<unsigned char>(code[0])) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[1])) << 8 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[2])) << 16 |
           static_cast<std::uint32_t>(static_cast<unsigned char>(code[3])) << 24;
}

// The header, then `texels` as they are (level 0's slices, level 1's …).
inline std::string dds_file(const DdsHeader& h, const std::vector<std::uint8_t>& texels) {
    std::string out = "DDS ";
    const bool dx10 = h.dxgi_format != 0;
    std::uint32_t flags = 0x1 | 0x2 | 0x4 | 0x1000;  // CAPS, HEIGHT, WIDTH, PIXELFORMAT
    if (h.mip_count) flags |= 0x20000;
    if (h.depth) flags |= 0x800000;
    put_u32(out, h.header_size);
    put_u32(out, flags);
    put_u32(out, h.height);
    put_u32(out, h.width);
    put_u32(out, h.width * (h.bits / 8));  // pitch
    put_u32(out, h.depth);
    put_u32(out, h.mip_count);
    for (int i = 0; i < 11; ++i) put_u32(out, 0);
    put_u32(out, 32);  // DDS_PIXELFORMAT
    put_u32(out, dx10 ? 0x4u : h.pixel_flags);
    put_u32(out, dx10 ? fourcc_of("DX10") : h.fourcc);
    put_u32(out, dx10 ? 0 : h.bits);
    for (const std::uint32_t mask : h.masks) put_u32(out, dx10 ? 0 : mask);
    put_u32(out, 0x1000 | (h.mip_count > 1 ? 0x400008u : 0u));  // TEXTURE, MIPMAP | COMPLEX
    put_u32(out, h.caps2 | (h.depth ? 0x200000u : 0u));
    for (int i = 0; i < 3; ++i) put_u32(out, 0);
    if (dx10) {
        put_u32(out, h.dxgi_format);
        put_u32(out, h.dx10_dimension);
        put_u32(out, 0);
        put_u32(out, h.dx10_array_size);
        put_u32(out, 0);
    }
    out.append(reinterpret_cast<const char*>(texels.data()), texels.size());
    return out;
}

}  // namespace tamarin::testing

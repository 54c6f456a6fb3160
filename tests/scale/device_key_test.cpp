// The device key goldens are filed under: stable across runs and driver updates of one device.
#include <gtest/gtest.h>

#include "platform/egl_devices.h"

namespace tamarin {
namespace {

TEST(DeviceKey, VendorAndRendererWithoutBuildDetails) {
    EXPECT_EQ(device_key("Mesa", "llvmpipe (LLVM 15.0.6, 256 bits)"), "mesa-llvmpipe");
    // Another LLVM or vector width is the same device.
    EXPECT_EQ(device_key("Mesa", "llvmpipe (LLVM 16.0.1, 128 bits)"), "mesa-llvmpipe");
    EXPECT_EQ(device_key("NVIDIA Corporation", "NVIDIA H100 80GB HBM3/PCIe/SSE2"),
              "nvidia-corporation-nvidia-h100-80gb-hbm3-pcie-sse2");
    EXPECT_EQ(device_key("AMD", "AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.6, DRM 3.54)"),
              "amd-amd-radeon-rx-7900-xtx");
    // Always a usable folder name.
    EXPECT_EQ(device_key("", ""), "unknown-device");
    EXPECT_EQ(device_key("../..", "/"), "unknown-device");
}

}  // namespace
}  // namespace tamarin

// Model files written by the tests themselves from a scene Mesh (no downloaded data): OBJ,
// ASCII PLY and glTF 2.0 as text, 3DS as its small binary chunk format. Each writer stores
// positions bit for bit (9 significant digits, or raw floats), so an imported mesh can be
// compared with the one it was written from.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scene/mesh.h"

namespace tamarin::testing {

struct ModelStreams {
    bool normals = true;
    bool texcoords = true;
    bool colors = false;  // PLY only: red green blue alpha as uchar
    bool second_texcoords = false;  // glTF only: TEXCOORD_1 from Mesh::texcoords1
};

inline std::string g9(double v) {
    char text[40];
    std::snprintf(text, sizeof text, "%.9g", v);
    return text;
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

inline void write_obj(const std::filesystem::path& file, const Mesh& mesh, ModelStreams s = {}) {
    std::string out = "# written by a Tamarin test\no Model\n";
    for (const auto& v : mesh.vertices) {
        out += "v " + g9(v.position.x) + " " + g9(v.position.y) + " " + g9(v.position.z) + "\n";
        if (s.texcoords) out += "vt " + g9(v.texcoord.x) + " " + g9(v.texcoord.y) + "\n";
        if (s.normals) out += "vn " + g9(v.normal.x) + " " + g9(v.normal.y) + " " + g9(v.normal.z) + "\n";
    }
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        out += "f";
        for (int c = 0; c < 3; ++c) {
            const std::string n = std::to_string(mesh.indices[i + c] + 1);
            out += " " + n;
            if (s.texcoords && s.normals) out += "/" + n + "/" + n;
            else if (s.texcoords) out += "/" + n;
            else if (s.normals) out += "//" + n;
        }
        out += "\n";
    }
    write_text(file, out);
}

inline void write_ply(const std::filesystem::path& file, const Mesh& mesh, ModelStreams s = {}) {
    std::string out = "ply\nformat ascii 1.0\ncomment written by a Tamarin test\n";
    out += "element vertex " + std::to_string(mesh.vertices.size()) + "\n";
    out += "property float x\nproperty float y\nproperty float z\n";
    if (s.normals) out += "property float nx\nproperty float ny\nproperty float nz\n";
    if (s.texcoords) out += "property float s\nproperty float t\n";
    if (s.colors) out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
    out += "element face " + std::to_string(mesh.indices.size() / 3) + "\n";
    out += "property list uchar int vertex_indices\nend_header\n";
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
        const auto& v = mesh.vertices[i];
        out += g9(v.position.x) + " " + g9(v.position.y) + " " + g9(v.position.z);
        if (s.normals) out += " " + g9(v.normal.x) + " " + g9(v.normal.y) + " " + g9(v.normal.z);
        if (s.texcoords) out += " " + g9(v.texcoord.x) + " " + g9(v.texcoord.y);
        if (s.colors) {
            const glm::vec4 c = i < mesh.colors.size() ? mesh.colors[i] : glm::vec4(1.0f);
            for (int k = 0; k < 4; ++k) out += " " + std::to_string(static_cast<int>(c[k] * 255.0f + 0.5f));
        }
        out += "\n";
    }
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        out += "3 " + std::to_string(mesh.indices[i]) + " " + std::to_string(mesh.indices[i + 1]) + " " +
               std::to_string(mesh.indices[i + 2]) + "\n";
    write_text(file, out);
}

inline std::string base64(const std::vector<std::uint8_t>& bytes) {
    static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t b0 = bytes[i], b1 = i + 1 < bytes.size() ? bytes[i + 1] : 0,
                            b2 = i + 2 < bytes.size() ? bytes[i + 2] : 0;
        const std::uint32_t n = (b0 << 16) | (b1 << 8) | b2;
        out += k[(n >> 18) & 63];
        out += k[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? k[n & 63] : '=';
    }
    return out;
}

template <class T>
void append_bytes(std::vector<std::uint8_t>& out, const T& value) {
    const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
    out.insert(out.end(), p, p + sizeof(T));
}

// glTF 2.0 with one embedded buffer; glTF's texture v runs downwards, so v is stored as 1 − v.
inline void write_gltf(const std::filesystem::path& file, const Mesh& mesh, ModelStreams s = {}) {
    std::vector<std::uint8_t> buffer;
    const std::size_t n = mesh.vertices.size();
    glm::vec3 low = mesh.vertices.front().position, high = low;
    for (const auto& v : mesh.vertices) {
        append_bytes(buffer, v.position);
        low = glm::min(low, v.position);
        high = glm::max(high, v.position);
    }
    const std::size_t normal_offset = buffer.size();
    if (s.normals)
        for (const auto& v : mesh.vertices) append_bytes(buffer, v.normal);
    const std::size_t uv_offset = buffer.size();
    if (s.texcoords)
        for (const auto& v : mesh.vertices) append_bytes(buffer, glm::vec2(v.texcoord.x, 1.0f - v.texcoord.y));
    const std::size_t uv1_offset = buffer.size();
    if (s.second_texcoords)
        for (const auto& t : mesh.texcoords1) append_bytes(buffer, glm::vec2(t.x, 1.0f - t.y));
    const std::size_t index_offset = buffer.size();
    for (const auto i : mesh.indices) append_bytes(buffer, i);

    std::string views, accessors, attributes;
    int view = 0;
    const auto add = [&](std::size_t offset, std::size_t length, int target, int type_code, std::size_t count,
                         const char* type, const std::string& extra) {
        if (view) views += ",", accessors += ",";
        views += "{\"buffer\":0,\"byteOffset\":" + std::to_string(offset) + ",\"byteLength\":" +
                 std::to_string(length) + ",\"target\":" + std::to_string(target) + "}";
        accessors += "{\"bufferView\":" + std::to_string(view) + ",\"componentType\":" + std::to_string(type_code) +
                     ",\"count\":" + std::to_string(count) + ",\"type\":\"" + type + "\"" + extra + "}";
        return view++;
    };
    const int position = add(0, n * 12, 34962, 5126, n, "VEC3",
                             ",\"min\":[" + g9(low.x) + "," + g9(low.y) + "," + g9(low.z) + "],\"max\":[" +
                                 g9(high.x) + "," + g9(high.y) + "," + g9(high.z) + "]");
    attributes = "\"POSITION\":" + std::to_string(position);
    if (s.normals) attributes += ",\"NORMAL\":" + std::to_string(add(normal_offset, n * 12, 34962, 5126, n, "VEC3", ""));
    if (s.texcoords) attributes += ",\"TEXCOORD_0\":" + std::to_string(add(uv_offset, n * 8, 34962, 5126, n, "VEC2", ""));
    if (s.second_texcoords)
        attributes += ",\"TEXCOORD_1\":" + std::to_string(add(uv1_offset, n * 8, 34962, 5126, n, "VEC2", ""));
    const int indices = add(index_offset, mesh.indices.size() * 4, 34963, 5125, mesh.indices.size(), "SCALAR", "");
    const std::string json =
        "{\"asset\":{\"version\":\"2.0\",\"generator\":\"a Tamarin test\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],"
        "\"nodes\":[{\"mesh\":0,\"name\":\"Model\"}],\"meshes\":[{\"name\":\"Model\",\"primitives\":[{\"attributes\":{" +
        attributes + "},\"indices\":" + std::to_string(indices) + ",\"mode\":4}]}],\"buffers\":[{\"byteLength\":" +
        std::to_string(buffer.size()) + ",\"uri\":\"data:application/octet-stream;base64," + base64(buffer) +
        "\"}],\"bufferViews\":[" + views + "],\"accessors\":[" + accessors + "]}";
    write_text(file, json);
}

// 3DS: chunks of (u16 id, u32 length including the 6-byte header). No normals in the format;
// one smoothing group for every face, so the importer's normals are smooth. Positions are
// stored as they are: Tamarin draws a 3DS file's vertices as stored, as RenderMonkey did.
inline void write_3ds(const std::filesystem::path& file, const Mesh& mesh, bool texcoords = true) {
    const auto chunk = [](std::uint16_t id, const std::vector<std::uint8_t>& body) {
        std::vector<std::uint8_t> out;
        append_bytes(out, id);
        append_bytes(out, static_cast<std::uint32_t>(body.size() + 6));
        out.insert(out.end(), body.begin(), body.end());
        return out;
    };
    const auto cat = [](std::vector<std::uint8_t> a, const std::vector<std::uint8_t>& b) {
        a.insert(a.end(), b.begin(), b.end());
        return a;
    };
    std::vector<std::uint8_t> vertices, uvs, faces, smoothing;
    append_bytes(vertices, static_cast<std::uint16_t>(mesh.vertices.size()));
    append_bytes(uvs, static_cast<std::uint16_t>(mesh.vertices.size()));
    for (const auto& v : mesh.vertices) {
        append_bytes(vertices, glm::vec3(v.position));
        append_bytes(uvs, v.texcoord);
    }
    append_bytes(faces, static_cast<std::uint16_t>(mesh.indices.size() / 3));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        for (int c = 0; c < 3; ++c) append_bytes(faces, static_cast<std::uint16_t>(mesh.indices[i + c]));
        append_bytes(faces, std::uint16_t{0});
        append_bytes(smoothing, std::uint32_t{1});
    }
    faces = cat(faces, chunk(0x4150, smoothing));
    std::vector<std::uint8_t> trimesh = chunk(0x4110, vertices);
    if (texcoords) trimesh = cat(trimesh, chunk(0x4140, uvs));
    trimesh = cat(trimesh, chunk(0x4120, faces));
    std::vector<std::uint8_t> object = {'M', 'o', 'd', 'e', 'l', 0};
    object = cat(object, chunk(0x4100, trimesh));
    std::vector<std::uint8_t> version;
    append_bytes(version, std::uint32_t{3});
    const std::vector<std::uint8_t> editor = cat(chunk(0x3D3E, version), chunk(0x4000, object));
    const std::vector<std::uint8_t> main = chunk(0x4D4D, cat(chunk(0x0002, version), chunk(0x3D3D, editor)));
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary).write(reinterpret_cast<const char*>(main.data()),
                                                 static_cast<std::streamsize>(main.size()));
}

}  // namespace tamarin::testing

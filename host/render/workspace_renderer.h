// A whole workspace ready to draw: one mesh, one texture library and one frame target shared
// by every technique. Planning (no GL) comes first so the caller can pick the context profile.
#pragma once

#include <algorithm>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "render/frame_read_ring.h"
#include "render/technique_renderer.h"
#include "scene/mesh.h"

namespace tamarin {

struct WorkspacePlan {
    Workspace workspace;        // with the camera framed when [scene.camera] frame = true
    std::vector<TechniquePlan> techniques;
    Mesh mesh;                  // built in, or imported from the model file
    Diagnostics notes;          // warnings of the import (what was generated), passed on by create()
    bool needs_compatibility() const;
};

// A technique left out of a plan, and why.
struct TechniqueFailure {
    std::string name;
    Diagnostic error;
};

// Plans every technique, or only the one named `only` (error when there is none by that name).
// With `failed`, a technique that cannot be planned is left out instead, its failure appended
// there; the result is an error only when no technique is left. `stages`: the model's import
// and each technique's plugin load and describe() run as watchdog stages, and what an earlier
// worker left out is reported in its place.
Expected<WorkspacePlan> plan_workspace(Workspace workspace, PluginRegistry& plugins,
                                       const ShaderLibrary& library, const std::string& only,
                                       std::vector<TechniqueFailure>* failed = nullptr, StageReporter stages = {});

class WorkspaceRenderer {
public:
    // Needs a current context. Null when any technique fails; `report` says why. With
    // `failed`, a technique that fails is left out instead (its name and first error appended
    // there, all its diagnostics in `report`), and the renderer is null only when none builds:
    // what a live session shows while one is broken, and what replay reports per technique.
    // `stages`: the watchdog's reporter; each technique's build and frames are its stages, and a
    // technique it left out is reported in its place.
    static std::unique_ptr<WorkspaceRenderer> create(WorkspacePlan plan, int width, int height,
                                                     FramePrecision precision, Diagnostics& report,
                                                     std::vector<TechniqueFailure>* failed = nullptr,
                                                     StageReporter stages = {});

    std::size_t technique_count() const { return m_techniques.size(); }
    TechniqueRenderer& technique(std::size_t i) { return *m_techniques[i]; }
    const TechniqueRenderer& technique(std::size_t i) const { return *m_techniques[i]; }
    const Workspace& workspace() const { return m_workspace; }
    const FrameTarget& target() const { return *m_target; }
    const TextureLibrary& textures() const { return m_textures; }
    const GpuMesh& mesh() const { return *m_mesh; }  // the scene's mesh, for upload figures

    // Renders technique `i` into the frame target and reads it back.
    Expected<Image> render_image(std::size_t i, const FrameInfo& frame);
    // The same into `image`, reusing its memory (FrameTarget::read_into).
    Status render_image_into(std::size_t i, const FrameInfo& frame, Image& image);

    // Pipelined read-back (replay): queue_frame() draws technique `i`'s frame and queues its
    // read in a ring of `depth` pixel-pack buffers; take_frame() gives the oldest queued frame,
    // byte for byte what render_image_into() gives. Depth 0 reads each frame as it is drawn
    // (render_image_into's path, one frame held). Queue only while !read_queue_full().
    void set_read_ring_depth(int depth);
    Status queue_frame(std::size_t i, const FrameInfo& frame);
    Status take_frame(Image& image);
    bool read_queue_full() const { return m_reads.size() >= std::max<std::size_t>(m_read_ring_depth, 1); }
    std::size_t frames_queued() const { return m_reads.size(); }

    // Hot reload: builds technique `i` anew from `plan`; on failure the old one stays in use
    // (a bad shader never blanks the view) and `report` says why. Returns whether it changed.
    bool replace_technique(std::size_t i, TechniquePlan plan, Diagnostics& report);
    // Forgets uploaded textures read from `file`, so the next build reloads them.
    void invalidate_texture_file(const std::filesystem::path& file) { m_textures.invalidate_file(file); }
    // The orbit camera of a window; generated sphere maps keep the workspace camera's view.
    void set_camera(const CameraDesc& camera) { m_workspace.scene.camera = camera; }
    // The window's light editor: the declared lights (as many as the manifest declares), read
    // by every technique's next draw; light 0 is also the light_* semantics' light.
    void set_lights(std::vector<LightDesc> lights) {
        m_workspace.scene.lights = std::move(lights);
        if (!m_workspace.scene.lights.empty()) m_workspace.scene.light = m_workspace.scene.lights.front();
    }

private:
    WorkspaceRenderer() = default;
    Workspace m_workspace;
    std::unique_ptr<GpuMesh> m_mesh;
    std::unique_ptr<GpuMesh> m_fullscreen;
    TextureLibrary m_textures;
    std::unique_ptr<FrameTarget> m_target;
    int m_width = 0, m_height = 0;
    StageReporter m_stages;
    std::vector<std::unique_ptr<TechniqueRenderer>> m_techniques;
    struct QueuedRead {
        std::size_t technique;
        std::uint32_t frame;
        Image read;  // depth 0: the frame, read as it was drawn
    };
    std::size_t m_read_ring_depth = 2;
    FrameReadRing m_read_ring{2};
    std::deque<QueuedRead> m_reads;  // what m_read_ring holds, oldest first
};

}  // namespace tamarin

// A plugin's per-technique state (create/destroy) and its per-frame update() hook, which sets
// value uniforms through a sink the host validates.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "plugin/plugin_library.h"

namespace tamarin {

class PluginInstance {
public:
    // Calls create() when the plugin has one. Fails when create() does.
    static Expected<std::unique_ptr<PluginInstance>> create(std::shared_ptr<PluginLibrary> library,
                                                            const TechniqueDescription& description);
    ~PluginInstance();
    PluginInstance(const PluginInstance&) = delete;
    PluginInstance& operator=(const PluginInstance&) = delete;

    bool has_update() const { return m_library->has_update(); }

    // Runs update() for a frame; afterwards values() holds every value uniform it set (the
    // last value wins). A failing update() is an error naming the plugin.
    Status update(const tam_frame& frame);
    const std::map<std::string, std::vector<double>>& values() const { return m_values; }

private:
    PluginInstance() = default;
    template <class T>
    static tam_result set_values(tam_uniform_sink* sink, const char* function, const char* name,
                                 const T* values, uint32_t count);
    static tam_result set_floats(tam_uniform_sink* sink, const char* name, const float* values,
                                 uint32_t count);
    static tam_result set_doubles(tam_uniform_sink* sink, const char* name, const double* values,
                                  uint32_t count);

    std::shared_ptr<PluginLibrary> m_library;
    const TechniqueDescription* m_description = nullptr;
    void* m_state = nullptr;
    bool m_created = true;  // false when create() crashed: destroy() is not called
    std::map<std::string, std::vector<double>> m_values;
};

}  // namespace tamarin

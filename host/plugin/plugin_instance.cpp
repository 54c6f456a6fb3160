#include "plugin/plugin_instance.h"

namespace tamarin {


Expected<std::unique_ptr<PluginInstance>> PluginInstance::create(
    std::shared_ptr<PluginLibrary> library, const TechniqueDescription& description) {
    std::unique_ptr<PluginInstance> instance(new PluginInstance());
    instance->m_library = std::move(library);
    instance->m_description = &description;
    const tam_plugin& table = instance->m_library->table();
    if (table.create) {
        tam_result result = TAM_ERROR_FAILED;
        PluginLibrary& library_ref = *instance->m_library;
        if (auto called = library_ref.call_guarded(
                "create()", [&] { result = table.create(&library_ref.host(), &instance->m_state); });
            !called) {
            instance->m_created = false;
            return called.error();
        }
        if (result != TAM_OK)
            return Diagnostic::error(instance->m_library->origin().string(), 0, 0,
                                     "plugin '" + instance->m_library->name() +
                                         "': create failed with result " +
                                         std::to_string(static_cast<int>(result)));
    }
    return instance;
}

PluginInstance::~PluginInstance() {
    const tam_plugin& table = m_library->table();
    // A plugin that crashed is not entered again, not even to clean up.
    if (table.destroy && m_created && !m_library->faulted())
        (void)m_library->call_guarded("destroy()", [&] { table.destroy(m_state); });
}

// Both setters check the name and the count alike; values are kept as doubles, so set_doubles
// reaches an int uniform exactly and set_floats is widened without loss.
template <class T>
tam_result PluginInstance::set_values(tam_uniform_sink* sink, const char* function, const char* name,
                                      const T* values, uint32_t count) {
    auto* self = reinterpret_cast<PluginInstance*>(sink);
    const tam_host& host = self->m_library->host();
    const UniformDescription* uniform = name ? self->m_description->find_uniform(name) : nullptr;
    if (!uniform || uniform->semantic != TAM_SEMANTIC_NONE) {
        host.log(host.log_user, TAM_LOG_ERROR,
                 (std::string("update: ") + function + "('" + (name ? name : "NULL") +
                  "'): not a value uniform declared by describe()").c_str());
        return TAM_ERROR_INVALID_ARGUMENT;
    }
    const std::size_t expected = std::size_t{component_count(uniform->type)} * uniform->elements();
    if (values == nullptr || count != expected) {
        host.log(host.log_user, TAM_LOG_ERROR,
                 ("update: " + std::string(function) + "('" + uniform->name + "'): expected " +
                  std::to_string(expected) + " values for a " + uniform_type_name(uniform->type) +
                  (uniform->array_length ? "[" + std::to_string(uniform->array_length) + "]" : "") +
                  ", got " + std::to_string(count))
                     .c_str());
        return TAM_ERROR_INVALID_ARGUMENT;
    }
    self->m_values[uniform->name].assign(values, values + count);
    return TAM_OK;
}

tam_result PluginInstance::set_floats(tam_uniform_sink* sink, const char* name, const float* values,
                                      uint32_t count) {
    return set_values(sink, "set_floats", name, values, count);
}

tam_result PluginInstance::set_doubles(tam_uniform_sink* sink, const char* name, const double* values,
                                       uint32_t count) {
    return set_values(sink, "set_doubles", name, values, count);
}

Status PluginInstance::update(const tam_frame& frame) {
    const tam_plugin& table = m_library->table();
    if (!table.update) return ok_status();
    static const tam_uniform_sink_api api{&PluginInstance::set_floats,
                                          static_cast<uint32_t>(sizeof(tam_uniform_sink_api)),
                                          &PluginInstance::set_doubles};
    tam_result result = TAM_ERROR_FAILED;
    if (auto called = m_library->call_guarded(
            "update()", [&] { result = table.update(m_state, &frame, &api, reinterpret_cast<tam_uniform_sink*>(this)); });
        !called)
        return called;
    if (result != TAM_OK)
        return Diagnostic::error(m_library->origin().string(), 0, 0,
                                 "plugin '" + m_library->name() + "': update failed with result " +
                                     std::to_string(static_cast<int>(result)));
    return ok_status();
}

}  // namespace tamarin

// [SECTION] Names of GL state as the manifest spells them
// [SECTION] A small node reader (positions, types, "did you mean")
// [SECTION] [[technique.pass]]
// [SECTION] [[technique.target]]
#include "workspace/pass_table.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <utility>

#include "workspace/pass_table_reader.h"

namespace tamarin {

namespace fs = std::filesystem;

// [SECTION] Names of GL state as the manifest spells them

namespace {

template <class E>
struct Named {
    const char* name;
    E value;
};

// Index k holds the enum value k, so a name is found by value without a search.
constexpr Named<tam_blend_factor> k_factors[] = {
    {"default", TAM_FACTOR_DEFAULT},
    {"zero", TAM_FACTOR_ZERO},
    {"one", TAM_FACTOR_ONE},
    {"src_color", TAM_FACTOR_SRC_COLOR},
    {"one_minus_src_color", TAM_FACTOR_ONE_MINUS_SRC_COLOR},
    {"dst_color", TAM_FACTOR_DST_COLOR},
    {"one_minus_dst_color", TAM_FACTOR_ONE_MINUS_DST_COLOR},
    {"src_alpha", TAM_FACTOR_SRC_ALPHA},
    {"one_minus_src_alpha", TAM_FACTOR_ONE_MINUS_SRC_ALPHA},
    {"dst_alpha", TAM_FACTOR_DST_ALPHA},
    {"one_minus_dst_alpha", TAM_FACTOR_ONE_MINUS_DST_ALPHA},
    {"constant_color", TAM_FACTOR_CONSTANT_COLOR},
    {"one_minus_constant_color", TAM_FACTOR_ONE_MINUS_CONSTANT_COLOR},
    {"constant_alpha", TAM_FACTOR_CONSTANT_ALPHA},
    {"one_minus_constant_alpha", TAM_FACTOR_ONE_MINUS_CONSTANT_ALPHA},
    {"src_alpha_saturate", TAM_FACTOR_SRC_ALPHA_SATURATE},
};
static_assert(std::size(k_factors) == TAM_FACTOR_COUNT_);

constexpr Named<tam_blend_op> k_ops[] = {
    {"default", TAM_OP_DEFAULT}, {"add", TAM_OP_ADD}, {"subtract", TAM_OP_SUBTRACT},
    {"reverse_subtract", TAM_OP_REVERSE_SUBTRACT}, {"min", TAM_OP_MIN}, {"max", TAM_OP_MAX},
};
static_assert(std::size(k_ops) == TAM_OP_COUNT_);

constexpr Named<tam_compare> k_compares[] = {
    {"default", TAM_COMPARE_DEFAULT}, {"never", TAM_COMPARE_NEVER},       {"less", TAM_COMPARE_LESS},
    {"equal", TAM_COMPARE_EQUAL},     {"lequal", TAM_COMPARE_LEQUAL},     {"greater", TAM_COMPARE_GREATER},
    {"notequal", TAM_COMPARE_NOTEQUAL}, {"gequal", TAM_COMPARE_GEQUAL}, {"always", TAM_COMPARE_ALWAYS},
};
static_assert(std::size(k_compares) == TAM_COMPARE_COUNT_);

template <class E, std::size_t N>
const char* name_of(const Named<E> (&table)[N], E value) {
    const auto k = static_cast<std::size_t>(value);
    return k < N ? table[k].name : "invalid";
}

}  // namespace

const char* blend_factor_name(tam_blend_factor factor) { return name_of(k_factors, factor); }
const char* blend_op_name(tam_blend_op op) { return name_of(k_ops, op); }
const char* compare_name(tam_compare compare) { return name_of(k_compares, compare); }

// [SECTION] A small node reader (positions, types, "did you mean")

namespace {

class NodeReader {
public:
    NodeReader(const std::string& file, std::vector<Diagnostic>& errors) : m_file(file), m_errors(errors) {}

    SourceLocation where(const toml::node& node) const {
        const auto& begin = node.source().begin;
        return {m_file, static_cast<int>(begin.line), static_cast<int>(begin.column)};
    }
    SourceLocation where(const toml::key& key) const {
        const auto& begin = key.source().begin;
        return {m_file, static_cast<int>(begin.line), static_cast<int>(begin.column)};
    }
    void error(const SourceLocation& at, std::string message) {
        m_errors.push_back(Diagnostic::error(at.file, at.line, at.column, std::move(message)));
    }
    void error(const toml::node& node, std::string message) { error(where(node), std::move(message)); }
    std::size_t error_count() const { return m_errors.size(); }

    static const char* type_of(const toml::node& node) {
        switch (node.type()) {
            case toml::node_type::string: return "a string";
            case toml::node_type::integer: return "an integer";
            case toml::node_type::floating_point: return "a float";
            case toml::node_type::boolean: return "a boolean";
            case toml::node_type::table: return "a table";
            case toml::node_type::array: return "an array";
            default: return "a date or time";
        }
    }

    void check_keys(const toml::table& table, const std::string& context, const std::vector<std::string>& known) {
        for (auto&& [key, node] : table) {
            const std::string word(key.str());
            if (std::find(known.begin(), known.end(), word) != known.end()) continue;
            const std::string near = nearest_word(word, known);
            std::string list;
            for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
            error(where(key), "unknown key '" + word + "' " + context +
                                  (near.empty() ? "; expected one of " + list : "; did you mean '" + near + "'?"));
        }
    }

    std::optional<std::string> string(const toml::node& node, const std::string& key) {
        if (const auto* s = node.as_string()) return s->get();
        error(node, "'" + key + "' must be a string, got " + type_of(node));
        return std::nullopt;
    }
    std::optional<bool> boolean(const toml::node& node, const std::string& key) {
        if (const auto* b = node.as_boolean()) return b->get();
        error(node, "'" + key + "' must be true or false, got " + type_of(node));
        return std::nullopt;
    }
    std::optional<double> number(const toml::node& node, const std::string& key, double low, double high) {
        std::optional<double> value;
        if (const auto* i = node.as_integer()) value = static_cast<double>(i->get());
        if (const auto* f = node.as_floating_point()) value = f->get();
        if (!value || !std::isfinite(*value) || *value < low || *value > high) {
            error(node, "'" + key + "' must be a number in [" + format(low) + ", " + format(high) + "], got " +
                            (value ? format(*value) : type_of(node)));
            return std::nullopt;
        }
        return value;
    }
    std::optional<int> integer(const toml::node& node, const std::string& key, int low, int high) {
        const auto* i = node.as_integer();
        if (!i || i->get() < low || i->get() > high) {
            error(node, "'" + key + "' must be an integer in " + std::to_string(low) + ".." + std::to_string(high) +
                            ", got " + (i ? std::to_string(i->get()) : type_of(node)));
            return std::nullopt;
        }
        return static_cast<int>(i->get());
    }
    // An array of exactly `count` elements, each read by `element`.
    template <class T, class F>
    std::optional<std::vector<T>> array(const toml::node& node, const std::string& key, std::size_t count,
                                        const char* what, F element) {
        const auto* a = node.as_array();
        if (!a || a->size() != count) {
            error(node, "'" + key + "' must be an array of " + std::to_string(count) + " " + what + ", got " +
                            (a ? std::to_string(a->size()) + " elements" : type_of(node)));
            return std::nullopt;
        }
        std::vector<T> out;
        for (std::size_t k = 0; k < count; ++k) {
            auto v = element(*a->get(k), key + "[" + std::to_string(k) + "]");
            if (!v) return std::nullopt;
            out.push_back(*v);
        }
        return out;
    }
    // A string naming one of `choices`; a near miss gets "did you mean".
    template <class E>
    std::optional<E> choice(const toml::node& node, const std::string& key,
                            std::initializer_list<std::pair<const char*, E>> choices) {
        std::vector<std::string> names;
        for (const auto& c : choices) names.emplace_back(c.first);
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        const auto* s = node.as_string();
        if (s)
            for (const auto& [name, value] : choices)
                if (s->get() == name) return value;
        const std::string near = s ? nearest_word(s->get(), names) : "";
        error(node, "'" + key + "' must be one of " + list + "; got " + (s ? "'" + s->get() + "'" : type_of(node)) +
                        (near.empty() ? "" : "; did you mean '" + near + "'?"));
        return std::nullopt;
    }
    template <class E, std::size_t N>
    std::optional<E> named(const toml::node& node, const std::string& key, const Named<E> (&table)[N]) {
        std::vector<std::string> names;
        for (std::size_t k = 1; k < N; ++k) names.emplace_back(table[k].name);  // "default" is not spelt
        const auto* s = node.as_string();
        if (s)
            for (std::size_t k = 1; k < N; ++k)
                if (s->get() == table[k].name) return table[k].value;
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        const std::string near = s ? nearest_word(s->get(), names) : "";
        error(node, "'" + key + "' must be one of " + list + "; got " + (s ? "'" + s->get() + "'" : type_of(node)) +
                        (near.empty() ? "" : "; did you mean '" + near + "'?"));
        return std::nullopt;
    }

private:
    static std::string format(double v) {
        std::string s = std::to_string(v);
        while (s.size() > 1 && s.back() == '0') s.pop_back();
        if (!s.empty() && s.back() == '.') s.pop_back();
        return s;
    }
    const std::string& m_file;
    std::vector<Diagnostic>& m_errors;
};

bool is_identifier(const std::string& s) {
    if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// [SECTION] [[technique.pass]]

const std::vector<std::string> k_pass_keys = {
    "name", "index", "vertex", "fragment", "target", "clear", "blend", "depth", "cull", "front_face",
    "polygon", "line_width", "point_size", "color_mask", "viewport", "geometry", "samplers"};

std::optional<BlendState> read_blend(NodeReader& r, const toml::node& node) {
    if (node.is_string()) {
        const auto preset = r.choice<tam_blend>(node, "blend", {{"none", TAM_BLEND_OPAQUE}, {"alpha", TAM_BLEND_ALPHA},
                                                                {"additive", TAM_BLEND_ADDITIVE},
                                                                {"multiply", TAM_BLEND_MULTIPLY}});
        if (!preset) return std::nullopt;
        return blend_state_of(*preset);
    }
    const auto* t = node.as_table();
    if (!t) {
        r.error(node, std::string("'blend' must be \"none\", \"alpha\", \"additive\", \"multiply\" or a table "
                                  "{ src, dst, op, src_alpha, dst_alpha, op_alpha }, got ") + NodeReader::type_of(node));
        return std::nullopt;
    }
    r.check_keys(*t, "in a pass's blend", {"src", "dst", "op", "src_alpha", "dst_alpha", "op_alpha"});
    const std::size_t before = r.error_count();
    BlendState s;
    s.enabled = true;
    const toml::node* src = t->get("src");
    const toml::node* dst = t->get("dst");
    if (!src || !dst) {
        r.error(node, "a pass's blend table needs both 'src' and 'dst' (e.g. src = \"src_alpha\", dst = "
                      "\"one_minus_src_alpha\")");
        return std::nullopt;
    }
    if (auto f = r.named(*src, "blend.src", k_factors)) s.src = s.src_alpha = *f;
    if (auto f = r.named(*dst, "blend.dst", k_factors)) s.dst = s.dst_alpha = *f;
    if (const auto* n = t->get("op")) if (auto o = r.named(*n, "blend.op", k_ops)) s.op = s.op_alpha = *o;
    if (const auto* n = t->get("src_alpha")) if (auto f = r.named(*n, "blend.src_alpha", k_factors)) s.src_alpha = *f;
    if (const auto* n = t->get("dst_alpha")) if (auto f = r.named(*n, "blend.dst_alpha", k_factors)) s.dst_alpha = *f;
    if (const auto* n = t->get("op_alpha")) if (auto o = r.named(*n, "blend.op_alpha", k_ops)) s.op_alpha = *o;
    if (r.error_count() != before) return std::nullopt;
    return s;
}

std::optional<DepthState> read_depth(NodeReader& r, const toml::node& node) {
    if (node.is_string()) {
        if (!r.choice<bool>(node, "depth", {{"off", false}})) return std::nullopt;
        return DepthState{false, TAM_COMPARE_ALWAYS, false};
    }
    const auto* t = node.as_table();
    if (!t) {
        r.error(node, std::string("'depth' must be \"off\" or a table { test = \"less\", write = true }, got ") +
                          NodeReader::type_of(node));
        return std::nullopt;
    }
    r.check_keys(*t, "in a pass's depth", {"test", "write"});
    DepthState s;  // less, with writes
    if (const auto* n = t->get("test")) {
        if (const auto* b = n->as_boolean(); b && !b->get()) {
            s.test = false;
            s.func = TAM_COMPARE_ALWAYS;
        } else if (auto f = r.named(*n, "depth.test", k_compares)) {
            s.func = *f;
        } else {
            return std::nullopt;
        }
    }
    if (const auto* n = t->get("write")) {
        const auto w = r.boolean(*n, "depth.write");
        if (!w) return std::nullopt;
        s.write = *w;
    }
    return s;
}

void read_clear(NodeReader& r, const toml::node& node, PassEntry& pass) {
    if (node.is_string()) {
        if (r.choice<bool>(node, "clear", {{"none", false}})) pass.clear = TAM_CLEAR_NONE;
        return;
    }
    const auto* t = node.as_table();
    if (!t) {
        r.error(node, std::string("'clear' must be \"none\" or a table { color = [r, g, b, a], depth = 1.0 }, got ") +
                          NodeReader::type_of(node));
        return;
    }
    r.check_keys(*t, "in a pass's clear", {"color", "depth"});
    const toml::node* color = t->get("color");
    const toml::node* depth = t->get("depth");
    if (!color && !depth) {
        r.error(node, "a pass's clear table names 'color', 'depth' or both; write clear = \"none\" for neither");
        return;
    }
    bool clear_color = false;
    if (color) {
        if (const auto* b = color->as_boolean()) {
            clear_color = b->get();  // true: the scene's clear colour
        } else if (auto c = r.array<float>(*color, "clear.color", 4, "numbers",
                                           [&](const toml::node& n, const std::string& k) -> std::optional<float> {
                                               auto v = r.number(n, k, -65504.0, 65504.0);
                                               return v ? std::optional<float>(static_cast<float>(*v)) : std::nullopt;
                                           })) {
            pass.clear_color = std::array<float, 4>{(*c)[0], (*c)[1], (*c)[2], (*c)[3]};
            clear_color = true;
        }
    }
    bool clear_depth = false;
    if (depth) {
        if (const auto* b = depth->as_boolean()) clear_depth = b->get();
        else if (auto d = r.number(*depth, "clear.depth", 0.0, 1.0)) {
            pass.clear_depth = *d;
            clear_depth = true;
        }
    }
    pass.clear = clear_color && clear_depth ? TAM_CLEAR_COLOR_DEPTH
                 : clear_color              ? TAM_CLEAR_COLOR
                 : clear_depth              ? TAM_CLEAR_DEPTH
                                            : TAM_CLEAR_NONE;
}

// A shader (inside the workspace), or with `assets` a model file, which may also come from the
// workspace's asset folders, as [scene.mesh] file does.
std::optional<Located<fs::path>> shader_file(NodeReader& r, const toml::node& node, const std::string& key,
                                             const fs::path& root, const std::vector<fs::path>& assets = {}) {
    const auto relative = r.string(node, key);
    if (!relative) return std::nullopt;
    auto resolved = resolve_asset(root, assets, *relative, r.where(node));
    if (!resolved) {
        const Diagnostic& d = resolved.error();
        r.error(SourceLocation{d.file, d.line, d.column}, d.message);
        return std::nullopt;
    }
    std::error_code ec;
    if (!fs::is_regular_file(*resolved, ec)) {
        r.error(node, "file '" + *relative + "' does not exist (or is not a regular file)");
        return std::nullopt;
    }
    return Located<fs::path>{*resolved, r.where(node)};
}

void read_pass(NodeReader& r, const toml::table& t, const fs::path& root, const std::vector<fs::path>& assets,
               PassEntry& pass) {
    r.check_keys(t, "in [[technique.pass]]", k_pass_keys);
    pass.where = r.where(t);
    if (const auto* n = t.get("name")) {
        if (auto s = r.string(*n, "name")) {
            if (is_identifier(*s)) pass.name = *s;
            else r.error(*n, "a pass's 'name' must be an identifier ([A-Za-z_][A-Za-z0-9_]*), got '" + *s + "'");
        }
    }
    if (const auto* n = t.get("index")) pass.index = r.integer(*n, "index", 0, 63);
    if (const auto* n = t.get("vertex")) pass.vertex = shader_file(r, *n, "vertex", root);
    if (const auto* n = t.get("fragment")) pass.fragment = shader_file(r, *n, "fragment", root);
    if (const auto* n = t.get("target")) {
        if (auto s = r.string(*n, "target")) pass.target = Located<std::string>{*s == "frame" ? "" : *s, r.where(*n)};
    }
    if (const auto* n = t.get("clear")) read_clear(r, *n, pass);
    if (const auto* n = t.get("blend")) pass.blend = read_blend(r, *n);
    if (const auto* n = t.get("depth")) pass.depth = read_depth(r, *n);
    if (const auto* n = t.get("cull"))
        pass.cull = r.choice<tam_cull>(*n, "cull", {{"back", TAM_CULL_BACK}, {"front", TAM_CULL_FRONT}, {"none", TAM_CULL_NONE}});
    if (const auto* n = t.get("front_face"))
        pass.front_face = r.choice<tam_front_face>(*n, "front_face", {{"ccw", TAM_FRONT_CCW}, {"cw", TAM_FRONT_CW}});
    if (const auto* n = t.get("polygon"))
        pass.polygon = r.choice<tam_polygon>(*n, "polygon", {{"fill", TAM_POLYGON_FILL}, {"line", TAM_POLYGON_LINE},
                                                             {"point", TAM_POLYGON_POINT}});
    if (const auto* n = t.get("line_width"))
        if (auto v = r.number(*n, "line_width", 1.0, 64.0)) pass.line_width = static_cast<float>(*v);
    if (const auto* n = t.get("point_size"))
        if (auto v = r.number(*n, "point_size", 1.0, 64.0)) pass.point_size = static_cast<float>(*v);
    if (const auto* n = t.get("color_mask")) {
        if (auto m = r.array<bool>(*n, "color_mask", 4, "booleans (red, green, blue, alpha)",
                                   [&](const toml::node& e, const std::string& k) { return r.boolean(e, k); }))
            pass.color_mask = std::array<bool, 4>{(*m)[0], (*m)[1], (*m)[2], (*m)[3]};
    }
    if (const auto* n = t.get("viewport")) {
        if (auto v = r.array<int>(*n, "viewport", 4, "integers (x, y, width, height)",
                                  [&](const toml::node& e, const std::string& k) { return r.integer(e, k, 0, 16384); })) {
            if ((*v)[2] == 0 || (*v)[3] == 0) r.error(*n, "'viewport' needs a width and height of at least 1 pixel");
            else pass.viewport = std::array<int, 4>{(*v)[0], (*v)[1], (*v)[2], (*v)[3]};
        }
    }
    if (const auto* n = t.get("geometry")) {
        if (auto s = r.string(*n, "geometry")) {
            PassGeometry g;
            const std::string& v = *s;
            if (v == "mesh") g.kind = TAM_GEOMETRY_MESH;
            else if (v == "fullscreen") g.kind = TAM_GEOMETRY_FULLSCREEN;
            else if (v == "plane" || v == "cube" || v == "uv_sphere" || v == "torus") g.builtin = v;
            else if (v.find('.') != std::string::npos || v.find('/') != std::string::npos) {
                if (auto file = shader_file(r, *n, "geometry", root, assets)) {
                    g.model = file->value;
                    // Read through the same confinement as the scene's model (its .mtl, .bin too).
                    g.read_roots = {root};
                    g.read_roots.insert(g.read_roots.end(), assets.begin(), assets.end());
                } else {
                    return;
                }
            } else {
                const std::vector<std::string> kinds = {"mesh", "fullscreen", "plane", "cube", "uv_sphere", "torus"};
                const std::string near = nearest_word(v, kinds);
                r.error(*n, "'geometry' must be mesh, fullscreen, plane, cube, uv_sphere, torus or a model file; got '" +
                                v + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?"));
                return;
            }
            pass.geometry = Located<PassGeometry>{g, r.where(*n)};
        }
    }
    if (const auto* n = t.get("samplers")) {
        const auto* table = n->as_table();
        if (!table) {
            r.error(*n, std::string("'samplers' must be a table { sampler = \"render target\" }, got ") + NodeReader::type_of(*n));
            return;
        }
        for (auto&& [key, value] : *table)
            if (auto s = r.string(value, "samplers." + std::string(key.str())))
                pass.samplers[std::string(key.str())] = Located<std::string>{*s, r.where(value)};
    }
}

}  // namespace

void read_pass_entries(const toml::node& node, const std::string& file, const fs::path& root,
                       const std::vector<fs::path>& assets, std::vector<Diagnostic>& errors,
                       std::vector<PassEntry>& out) {
    NodeReader r(file, errors);
    const auto* array = node.as_array();
    if (!array || !array->is_array_of_tables()) {
        r.error(node, std::string("'pass' must be an array of tables, written [[technique.pass]]; got ") +
                          NodeReader::type_of(node));
        return;
    }
    if (array->size() > 64) {
        r.error(node, "a technique has at most 64 passes, got " + std::to_string(array->size()));
        return;
    }
    for (const auto& element : *array) {
        PassEntry pass;
        read_pass(r, *element.as_table(), root, assets, pass);
        out.push_back(std::move(pass));
    }
}

// [SECTION] [[technique.target]]

void read_target_entries(const toml::node& node, const std::string& file, std::vector<Diagnostic>& errors,
                         std::vector<TargetEntry>& out) {
    NodeReader r(file, errors);
    const auto* array = node.as_array();
    if (!array || !array->is_array_of_tables()) {
        r.error(node, std::string("'target' must be an array of tables, written [[technique.target]]; got ") +
                          NodeReader::type_of(node));
        return;
    }
    for (const auto& element : *array) {
        const toml::table& t = *element.as_table();
        r.check_keys(t, "in [[technique.target]]",
                     {"name", "kind", "size", "scale", "format", "mipmapped", "depth", "attachments"});
        TargetEntry target;
        target.where = r.where(t);
        const toml::node* name = t.get("name");
        if (!name) {
            r.error(t, "[[technique.target]] is missing the required key 'name'");
            continue;
        }
        if (auto s = r.string(*name, "name")) {
            if (!is_identifier(*s)) {
                r.error(*name, "a target's 'name' must be an identifier ([A-Za-z_][A-Za-z0-9_]*), got '" + *s + "'");
                continue;
            }
            for (const auto& other : out)
                if (other.name == *s) r.error(*name, "target name '" + *s + "' is already used at line " +
                                                         std::to_string(other.where.line));
            target.name = *s;
        } else {
            continue;
        }
        if (const auto* n = t.get("kind"))
            if (auto k = r.choice<tam_target_kind>(*n, "kind", {{"2d", TAM_TARGET_2D}, {"cube", TAM_TARGET_CUBE}}))
                target.kind = *k;
        if (const auto* n = t.get("size")) {
            if (n->is_integer()) {
                if (auto v = r.integer(*n, "size", 1, 8192)) target.width = target.height = *v;
            } else if (auto v = r.array<int>(*n, "size", 2, "integers (width, height)",
                                             [&](const toml::node& e, const std::string& k) { return r.integer(e, k, 1, 8192); })) {
                target.width = (*v)[0];
                target.height = (*v)[1];
            }
            if (target.kind == TAM_TARGET_CUBE && target.width != target.height)
                r.error(*n, "a cube target's faces are square: give one size");
        }
        if (const auto* n = t.get("scale")) {
            if (auto v = r.number(*n, "scale", 1.0 / 64.0, 4.0)) target.scale = *v;
            if (t.get("size") || target.kind == TAM_TARGET_CUBE)
                r.error(*n, "'scale' sizes a 2D target by the frame: give either 'size' or 'scale'");
        }
        if (const auto* n = t.get("format"))
            if (auto f = r.choice<tam_target_format>(*n, "format", {{"rgba8", TAM_FORMAT_RGBA8_SRGB},
                                                                    {"rgba16f", TAM_FORMAT_RGBA16F},
                                                                    {"rgba32f", TAM_FORMAT_RGBA32F}}))
                target.format = *f;
        if (const auto* n = t.get("mipmapped"))
            if (auto b = r.boolean(*n, "mipmapped")) target.mipmapped = *b;
        if (const auto* n = t.get("depth"))
            if (auto b = r.boolean(*n, "depth")) target.depth = *b;
        if (const auto* n = t.get("attachments")) {
            if (auto v = r.integer(*n, "attachments", 1, 8)) target.color_attachments = *v;
            if (target.kind == TAM_TARGET_CUBE && target.color_attachments > 1)
                r.error(*n, "a cube target has one colour attachment");
        }
        out.push_back(std::move(target));
    }
}

}  // namespace tamarin

// Cache I/O (docs/CACHE.md).
#include "sim/cache.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"

namespace iamatree::sim {

static_assert(std::endian::native == std::endian::little, "cache I/O assumes a little-endian host");

namespace {

constexpr char kMagic[8] = {'I', 'A', 'T', 'C', 'A', 'C', 'H', 'E'};
constexpr char kTrailer[8] = {'I', 'A', 'T', 'E', 'N', 'D', '\0', '\0'};

class Writer {
public:
    template <class T>
    void put(T v) {
        char b[sizeof(T)];
        std::memcpy(b, &v, sizeof(T));
        m_out.append(b, sizeof(T));
    }
    void vec(const Vec3& v) { put(v.x), put(v.y), put(v.z); }
    void vecf(const Vec3f& v) { put(v.x), put(v.y), put(v.z); }
    void str(const std::string& s) {
        put(static_cast<std::uint32_t>(s.size()));
        m_out.append(s);
    }
    void raw(const char* p, std::size_t n) { m_out.append(p, n); }
    std::string& out() { return m_out; }

private:
    std::string m_out;
};

class Reader {
public:
    Reader(const std::string& bytes, std::string name) : m_b(bytes), m_name(std::move(name)) {}
    template <class T>
    T get() {
        need(sizeof(T));
        T v;
        std::memcpy(&v, m_b.data() + m_pos, sizeof(T));
        m_pos += sizeof(T);
        return v;
    }
    Vec3 vec() {
        const double x = get<double>(), y = get<double>(), z = get<double>();
        return {x, y, z};
    }
    Vec3f vecf() {
        const float x = get<float>(), y = get<float>(), z = get<float>();
        return {x, y, z};
    }
    std::string str() {
        const auto n = get<std::uint32_t>();
        if (n > 4096) fail("string of " + std::to_string(n) + " bytes (corrupt cache)");
        need(n);
        std::string s = m_b.substr(m_pos, n);
        m_pos += n;
        return s;
    }
    void need(std::size_t n) const {
        if (m_pos + n > m_b.size())
            fail("truncated cache (needs " + std::to_string(n) + " more bytes at offset " +
                 std::to_string(m_pos) + ", file has " + std::to_string(m_b.size()) + ")");
    }
    std::size_t pos() const { return m_pos; }
    void seek(std::size_t p) {
        if (p > m_b.size())
            fail("frame offset " + std::to_string(p) + " beyond the end of the file");
        m_pos = p;
    }
    [[noreturn]] void fail(const std::string& msg) const { throw_input_error(m_name, 0, msg); }

private:
    const std::string& m_b;
    std::string m_name;
    std::size_t m_pos = 0;
};

// Controls: every field of mapping/control_fields.h in declaration order (Vec3 as 3 doubles).
void put_field(Writer& w, const Vec3& v) { w.vec(v); }
void put_field(Writer& w, double v) { w.put(v); }
void get_field(Reader& r, Vec3& v) { v = r.vec(); }
void get_field(Reader& r, double& v) { v = r.get<double>(); }

void put_controls(Writer& w, const ControlSnapshot& c) {
    mapping::for_each_control_field(
        [&](mapping::Parameter, auto member) { put_field(w, c.*member); });
}

ControlSnapshot get_controls(Reader& r) {
    ControlSnapshot c;
    mapping::for_each_control_field(
        [&](mapping::Parameter, auto member) { get_field(r, c.*member); });
    return c;
}

void put_frame(Writer& w, const FrameState& f) {
    w.put(static_cast<std::int32_t>(f.frame));
    w.put(f.time_s);
    w.put(f.step);
    for (const TreeState& t : f.trees) {
        for (const Vec3& p : t.particles) w.vec(p);
        for (const Vec3& v : t.velocities) w.vec(v);
        for (const SplineState& s : t.splines) w.vec(s.p0), w.vec(s.m0), w.vec(s.p1), w.vec(s.m1);
        put_controls(w, t.controls);
        w.put(static_cast<std::uint32_t>(t.leaves.size()));
        for (const LeafState& l : t.leaves) {
            w.put(l.id);
            w.put(static_cast<std::int32_t>(l.emitter));
            w.vec(l.position);
            w.vec(l.velocity);
            for (double v : {l.age_s, l.lifetime_s, l.size, l.hue_control, l.value_control})
                w.put(v);
            w.vecf(l.albedo);
        }
    }
}

FrameState get_frame(Reader& r, std::size_t tree_count) {
    FrameState f;
    f.frame = r.get<std::int32_t>();
    f.time_s = r.get<double>();
    f.step = r.get<std::int64_t>();
    f.trees.resize(tree_count);
    for (TreeState& t : f.trees) {
        for (Vec3& p : t.particles) p = r.vec();
        for (Vec3& v : t.velocities) v = r.vec();
        for (SplineState& s : t.splines) {
            s.p0 = r.vec();
            s.m0 = r.vec();
            s.p1 = r.vec();
            s.m1 = r.vec();
        }
        t.controls = get_controls(r);
        const auto n = r.get<std::uint32_t>();
        r.need(static_cast<std::size_t>(n) * 112);  // bytes per leaf record
        t.leaves.resize(n);
        for (LeafState& l : t.leaves) {
            l.id = r.get<std::uint64_t>();
            l.emitter = r.get<std::int32_t>();
            l.position = r.vec();
            l.velocity = r.vec();
            for (double* v : {&l.age_s, &l.lifetime_s, &l.size, &l.hue_control, &l.value_control})
                *v = r.get<double>();
            l.albedo = r.vecf();
        }
    }
    return f;
}

}  // namespace

std::string encode_cache(const CacheData& d) {
    Writer w;
    w.raw(kMagic, 8);
    w.put(kCacheVersion);
    w.put(d.fps);
    w.put(d.rate_hz);
    w.str(d.animation_hash);
    w.put(static_cast<std::uint32_t>(d.trees.size()));
    w.put(static_cast<std::uint32_t>(d.frames.size()));
    for (const TreeInfo& t : d.trees) {
        w.str(t.name);
        w.str(t.bark_material);
        w.str(t.leaf_material);
        w.vec(t.trunk_p0);
        w.vec(t.trunk_p1);
        w.put(t.trunk_radius_base);
        w.put(t.trunk_radius_top);
        for (double r : t.branch_radius_base) w.put(r);
        for (double r : t.branch_radius_tip) w.put(r);
    }
    // Frame index: byte offset of each frame record (patched below), for random access.
    const std::size_t index_pos = w.out().size();
    for (std::size_t i = 0; i < d.frames.size(); ++i) w.put(std::uint64_t{0});
    for (std::size_t i = 0; i < d.frames.size(); ++i) {
        const std::uint64_t off = w.out().size();
        std::memcpy(w.out().data() + index_pos + 8 * i, &off, 8);
        if (d.frames[i].trees.size() != d.trees.size())
            throw_internal_error("cache frame " + std::to_string(i) +
                                 " has the wrong number of trees");
        put_frame(w, d.frames[i]);
    }
    const std::uint64_t sum = fnv1a(w.out());
    w.raw(kTrailer, 8);
    w.put(sum);
    return std::move(w.out());
}

CacheData decode_cache(const std::string& bytes, const std::string& name) {
    Reader r(bytes, name);
    r.need(8);
    if (std::memcmp(bytes.data(), kMagic, 8) != 0) {
        if (!bytes.empty() && bytes[0] == '{')
            r.fail(
                "this is a JSON cache (for inspection only); write a binary cache with "
                "'iamatree simulate SCENE' (--format binary)");
        r.fail("not an iamatree cache (expected the magic IATCACHE)");
    }
    r.seek(8);
    const auto version = r.get<std::uint32_t>();
    if (version != kCacheVersion)
        r.fail("cache format version " + std::to_string(version) + " is not supported (expected " +
               std::to_string(kCacheVersion) + "); re-run 'iamatree simulate'");
    if (bytes.size() < 16 + 12 || std::memcmp(bytes.data() + bytes.size() - 16, kTrailer, 8) != 0)
        r.fail("truncated cache (no end marker); re-run 'iamatree simulate'");
    std::uint64_t sum;
    std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
    if (sum != fnv1a(std::string_view(bytes).substr(0, bytes.size() - 16)))
        r.fail("corrupt cache (checksum mismatch)");
    CacheData d;
    d.fps = r.get<double>();
    d.rate_hz = r.get<double>();
    d.animation_hash = r.str();
    const auto trees = r.get<std::uint32_t>(), frames = r.get<std::uint32_t>();
    if (!(d.fps > 0 && d.rate_hz > 0) || trees > 1000) r.fail("corrupt cache header");
    for (std::uint32_t i = 0; i < trees; ++i) {
        TreeInfo t;
        t.name = r.str();
        t.bark_material = r.str();
        t.leaf_material = r.str();
        t.trunk_p0 = r.vec();
        t.trunk_p1 = r.vec();
        t.trunk_radius_base = r.get<double>();
        t.trunk_radius_top = r.get<double>();
        for (double& v : t.branch_radius_base) v = r.get<double>();
        for (double& v : t.branch_radius_tip) v = r.get<double>();
        d.trees.push_back(std::move(t));
    }
    r.need(static_cast<std::size_t>(frames) * 8);
    std::vector<std::uint64_t> offsets(frames);
    for (auto& o : offsets) o = r.get<std::uint64_t>();
    d.frames.reserve(frames);
    for (std::uint32_t i = 0; i < frames; ++i) {
        r.seek(static_cast<std::size_t>(offsets[i]));
        d.frames.push_back(get_frame(r, trees));
    }
    return d;
}

void write_cache_binary(const CacheData& data, const std::string& path) {
    write_file_atomically(path, encode_cache(data));
}

namespace {
nlohmann::json j3(const Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
nlohmann::json j3(const Vec3f& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
nlohmann::json json_value(const Vec3& v) { return j3(v); }
nlohmann::json json_value(double v) { return v; }
}  // namespace

void write_cache_json(const CacheData& d, const std::string& path) {
    using nlohmann::json;
    json root;
    root["format"] = "iamatree-cache";
    root["version"] = kCacheVersion;
    root["fps"] = d.fps;
    root["rate_hz"] = d.rate_hz;
    root["animation_hash"] = d.animation_hash;
    json trees = json::array();
    for (const TreeInfo& t : d.trees) {
        trees.push_back({{"name", t.name},
                         {"bark_material", t.bark_material},
                         {"leaf_material", t.leaf_material},
                         {"trunk_p0", j3(t.trunk_p0)},
                         {"trunk_p1", j3(t.trunk_p1)},
                         {"trunk_radius_base", t.trunk_radius_base},
                         {"trunk_radius_top", t.trunk_radius_top},
                         {"branch_radius_base", t.branch_radius_base},
                         {"branch_radius_tip", t.branch_radius_tip}});
    }
    root["trees"] = trees;
    json frames = json::array();
    for (const FrameState& f : d.frames) {
        json jt = json::array();
        for (const TreeState& t : f.trees) {
            json parts = json::array(), vels = json::array(), splines = json::array(),
                 leaves = json::array();
            for (const Vec3& p : t.particles) parts.push_back(j3(p));
            for (const Vec3& v : t.velocities) vels.push_back(j3(v));
            for (const SplineState& s : t.splines)
                splines.push_back(
                    {{"p0", j3(s.p0)}, {"m0", j3(s.m0)}, {"p1", j3(s.p1)}, {"m1", j3(s.m1)}});
            for (const LeafState& l : t.leaves)
                leaves.push_back({{"id", l.id},
                                  {"emitter", l.emitter},
                                  {"position", j3(l.position)},
                                  {"velocity", j3(l.velocity)},
                                  {"age_s", l.age_s},
                                  {"lifetime_s", l.lifetime_s},
                                  {"size", l.size},
                                  {"hue_control", l.hue_control},
                                  {"value_control", l.value_control},
                                  {"albedo", j3(l.albedo)}});
            nlohmann::json controls;
            mapping::for_each_control_field([&](mapping::Parameter p, auto member) {
                controls[std::string(enum_name(p))] = json_value(t.controls.*member);
            });
            jt.push_back({{"particles", parts},
                          {"velocities", vels},
                          {"splines", splines},
                          {"controls", controls},
                          {"leaves", leaves}});
        }
        frames.push_back(
            {{"frame", f.frame}, {"time_s", f.time_s}, {"step", f.step}, {"trees", jt}});
    }
    root["frames"] = frames;
    write_file_atomically(path, root.dump(1) + "\n");
}

CacheData read_cache(const std::string& path) { return decode_cache(read_file(path), path); }

bool all_finite(const FrameState& f) {
    auto ok = [](const Vec3& v) {
        return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
    };
    for (const TreeState& t : f.trees) {
        for (const Vec3& p : t.particles)
            if (!ok(p)) return false;
        for (const Vec3& v : t.velocities)
            if (!ok(v)) return false;
        for (const SplineState& s : t.splines)
            if (!ok(s.p0) || !ok(s.m0) || !ok(s.p1) || !ok(s.m1)) return false;
        for (const LeafState& l : t.leaves)
            if (!ok(l.position) || !ok(l.velocity) || !std::isfinite(l.size) ||
                !std::isfinite(l.age_s))
                return false;
    }
    return true;
}

}  // namespace iamatree::sim

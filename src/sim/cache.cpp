// Cache I/O, version 3 (docs/CACHE.md).
#include "sim/cache.h"

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/input_file.h"

namespace iamatree::sim {

static_assert(std::endian::native == std::endian::little, "cache I/O assumes a little-endian host");

namespace {

constexpr char kMagic[8] = {'I', 'A', 'T', 'C', 'A', 'C', 'H', 'E'};
constexpr char kTrailer[8] = {'I', 'A', 'T', 'E', 'N', 'D', '\0', '\0'};
constexpr std::uint64_t kTrailerBytes = 32;  // magic, header size, index offset, checksum
constexpr std::uint64_t kIndexEntryBytes = 40;
constexpr std::uint64_t kMaxString = 4096;
constexpr std::uint32_t kMaxTrees = 1000;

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
        if (s.size() > kMaxString)
            throw_internal_error("cache string longer than 4096 bytes: " + s.substr(0, 40));
        put(static_cast<std::uint32_t>(s.size()));
        m_out.append(s);
    }
    void raw(const char* p, std::size_t n) { m_out.append(p, n); }
    std::string& out() { return m_out; }

private:
    std::string m_out;
};

// Parses one block read from the file; `base` is its offset in the file, for messages.
class Reader {
public:
    Reader(const std::string& bytes, const std::string& name, std::uint64_t base)
        : m_b(bytes), m_name(name), m_base(base) {}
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
        if (n > kMaxString) fail("string of " + std::to_string(n) + " bytes (corrupt cache)");
        need(n);
        std::string s = m_b.substr(m_pos, n);
        m_pos += n;
        return s;
    }
    void need(std::uint64_t n) const {
        if (m_pos + n > m_b.size())
            fail("corrupt cache (a record needs " + std::to_string(n) + " more bytes at byte " +
                 std::to_string(m_base + m_pos) + ")");
    }
    std::size_t pos() const { return m_pos; }
    bool at_end() const { return m_pos == m_b.size(); }
    [[noreturn]] void fail(const std::string& msg) const { throw_input_error(m_name, 0, msg); }

private:
    const std::string& m_b;
    const std::string& m_name;
    std::uint64_t m_base;
    std::size_t m_pos = 0;
};

// Controls: every field of mapping/control_fields.h in declaration order (Vec3 as 3 doubles).
void put_field(Writer& w, const Vec3& v) { w.vec(v); }
void put_field(Writer& w, double v) { w.put(v); }
void get_field(Reader& r, Vec3& v) { v = r.vec(); }
void get_field(Reader& r, double& v) { v = r.get<double>(); }

void put_tree_state(Writer& w, const TreeState& t) {
    const std::size_t start = w.out().size();
    for (const Vec3& p : t.particles) w.vec(p);
    for (const Vec3& v : t.velocities) w.vec(v);
    for (const SplineState& s : t.splines) w.vec(s.p0), w.vec(s.m0), w.vec(s.p1), w.vec(s.m1);
    mapping::for_each_control_field(
        [&](mapping::Parameter, auto member) { put_field(w, t.controls.*member); });
    if (w.out().size() - start != kCacheTreeStateBytes)
        throw_internal_error("a cached tree state is not kCacheTreeStateBytes long");
}

TreeState get_tree_state(Reader& r) {
    TreeState t;
    for (Vec3& p : t.particles) p = r.vec();
    for (Vec3& v : t.velocities) v = r.vec();
    for (SplineState& s : t.splines) {
        s.p0 = r.vec();
        s.m0 = r.vec();
        s.p1 = r.vec();
        s.m1 = r.vec();
    }
    mapping::for_each_control_field(
        [&](mapping::Parameter, auto member) { get_field(r, t.controls.*member); });
    return t;
}

// Emitter and tree are bits of the id (sim/leaves.h leaf_id); age 0 at birth.
void put_birth(Writer& w, const LeafBirth& b) {
    const LeafState& l = b.born;
    w.put(l.id);
    w.vec(l.position);
    w.vec(l.velocity);
    for (double v : {l.lifetime_s, l.size, l.hue_control, l.value_control}) w.put(v);
    w.vecf(l.albedo);
    w.put(b.birth_step);
    w.put(static_cast<std::uint32_t>(b.death_step - b.birth_step));
}

LeafBirth get_birth(Reader& r) {
    LeafBirth b;
    LeafState& l = b.born;
    l.id = r.get<std::uint64_t>();
    l.emitter = static_cast<int>((l.id >> 40) & 0xFF);
    l.position = r.vec();
    l.velocity = r.vec();
    for (double* v : {&l.lifetime_s, &l.size, &l.hue_control, &l.value_control})
        *v = r.get<double>();
    l.albedo = r.vecf();
    b.birth_step = r.get<std::int64_t>();
    b.death_step = b.birth_step + r.get<std::uint32_t>();
    return b;
}

// The TreeStates a record carries, in order: one per tree, then the motion-blur instants
// (each its time and one state per tree; none for sharp frames). Read back in CacheReader::state.
void put_states(Writer& w, const FrameRecord& f) {
    w.put(static_cast<std::int32_t>(f.frame));
    w.put(f.time_s);
    w.put(f.step);
    w.put(f.first_live_frame);
    w.put(static_cast<std::uint32_t>(f.trees.size()));
    for (const TreeState& t : f.trees) put_tree_state(w, t);
    w.put(static_cast<std::uint32_t>(f.shutter.size()));
    for (const ShutterState& s : f.shutter) {
        if (s.trees.size() != f.trees.size())
            throw_internal_error("a shutter instant has another tree count than its frame");
        w.put(s.time_s);
        for (const TreeState& t : s.trees) put_tree_state(w, t);
    }
}

void put_births(Writer& w, const FrameRecord& f) {
    for (const auto& tree : f.births) {
        w.put(static_cast<std::uint32_t>(tree.size()));
        for (const LeafBirth& b : tree) put_birth(w, b);
    }
}

void put_header(Writer& w, const CacheHeader& d, std::size_t frames) {
    w.raw(kMagic, 8);
    w.put(kCacheVersion);
    w.put(d.fps);
    w.put(d.rate_hz);
    w.str(d.animation_hash);
    w.put(d.shutter);
    w.put(static_cast<std::uint32_t>(d.trees.size()));
    w.put(static_cast<std::uint32_t>(frames));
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
}

// Header fields after the version; the frame count.
std::uint32_t get_header(Reader& r, CacheHeader& d) {
    d.fps = r.get<double>();
    d.rate_hz = r.get<double>();
    d.animation_hash = r.str();
    d.shutter = r.get<double>();
    const auto trees = r.get<std::uint32_t>(), frames = r.get<std::uint32_t>();
    if (!(d.fps > 0 && d.rate_hz > 0) || trees > kMaxTrees || !(d.shutter >= 0 && d.shutter <= 1))
        r.fail("corrupt cache header");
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
    return frames;
}

// Streams blocks to `out`, keeping the offset.
// The failed write's own reason (errno of the write(2) a stream failed on: "No space left on
// device", "Input/output error"), not a guess.
std::string write_failure() {
    const int e = errno;
    return std::string("cannot write the cache: ") + (e ? std::strerror(e) : "write failed");
}

struct Sink {
    std::ostream& out;
    const std::string& name;
    std::uint64_t offset = 0;
    void write(const std::string& bytes) {
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        check();
        offset += bytes.size();
    }
    void check() const {
        if (!out) throw_input_error(name, 0, write_failure());
    }
};

std::string version_problem(std::uint32_t version) {
    return "cache format version " + std::to_string(version) +
           " is not supported (this build reads version " + std::to_string(kCacheVersion) +
           ", which stores each leaf once at its birth); re-run 'iamatree simulate SCENE' to "
           "write a new cache";
}

}  // namespace

std::uint64_t cache_size_bound(std::uint64_t trees, std::uint64_t frames, std::uint64_t births,
                               std::uint64_t shutter_instants) {
    const std::uint64_t header = 8 + 4 + 16 + (4 + kMaxString) + 8 + 8 +
                                 trees * (3 * (4 + kMaxString) + 2 * 24 + 2 * 8 + 6 * 8);
    return header + kTrailerBytes +
           frames *
               (kCacheFrameBytes + trees * (kCacheTreeStateBytes + kCacheTreeBirthCountBytes) +
                shutter_instants * (kCacheShutterInstantBytes + trees * kCacheTreeStateBytes)) +
           births * kCacheBirthBytes;
}

void write_cache(const CacheHeader& d, const std::vector<FrameRecord>& records, std::ostream& out,
                 const std::string& name) {
    Sink sink{out, name};
    Writer head;
    put_header(head, d, records.size());
    const std::uint64_t header_size = head.out().size();
    std::uint64_t sum = fnv1a(head.out());
    sink.write(head.out());
    Writer index;
    for (const FrameRecord& f : records) {
        if (f.trees.size() != d.trees.size() || f.births.size() != d.trees.size())
            throw_internal_error("cache frame " + std::to_string(f.frame) +
                                 " has the wrong number of trees");
        Writer states, births;
        put_states(states, f);
        put_births(births, f);
        index.put(sink.offset);
        index.put(sink.offset + states.out().size());
        index.put(sink.offset + states.out().size() + births.out().size());
        index.put(fnv1a(states.out()));
        index.put(fnv1a(births.out()));
        sink.write(states.out());
        sink.write(births.out());
    }
    const std::uint64_t index_offset = sink.offset;
    sum = fnv1a(index.out(), sum);
    sink.write(index.out());
    Writer trailer;
    trailer.raw(kTrailer, 8);
    trailer.put(header_size);
    trailer.put(index_offset);
    trailer.put(sum);
    sink.write(trailer.out());
    out.flush();
    sink.check();
}

void write_cache_binary(const CacheHeader& d, const std::vector<FrameRecord>& records,
                        const std::string& path) {
    write_atomically(path, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw_input_error(tmp.string(), 0, "cannot open for writing");
        write_cache(d, records, out, path);
        out.close();
        if (!out) throw_input_error(path, 0, write_failure());
    });
}

// ------------------------------------------------------------------------------------ reader

struct CacheReader::File {
    std::ifstream in;
    std::uint64_t bytes_read = 0;
};

CacheReader::~CacheReader() = default;

std::string CacheReader::read_range(std::uint64_t offset, std::uint64_t size) const {
    if (offset > m_file_size || size > m_file_size - offset)
        throw_input_error(m_path, 0,
                          "corrupt cache (bytes " + std::to_string(offset) + "+" +
                              std::to_string(size) + " beyond the end of the file, " +
                              std::to_string(m_file_size) + " bytes)");
    std::string bytes(static_cast<std::size_t>(size), '\0');
    m_file->in.clear();
    m_file->in.seekg(static_cast<std::streamoff>(offset));
    m_file->in.read(bytes.data(), static_cast<std::streamsize>(size));
    if (!m_file->in)
        throw_input_error(m_path, 0,
                          "cannot read bytes " + std::to_string(offset) + "+" +
                              std::to_string(size) + " (file changed or truncated?)");
    m_file->bytes_read += size;
    return bytes;
}

std::uint64_t CacheReader::bytes_read() const {
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_file->bytes_read;
}

std::shared_ptr<CacheReader> CacheReader::open(const std::string& path) {
    require_regular_file(path);
    std::shared_ptr<CacheReader> c(new CacheReader());
    c->m_path = path;
    c->m_file = std::make_unique<File>();
    c->m_file->in.open(path, std::ios::binary);
    if (!c->m_file->in) throw_input_error(path, 0, "cannot open the cache");
    c->m_file->in.seekg(0, std::ios::end);
    c->m_file_size = static_cast<std::uint64_t>(c->m_file->in.tellg());
    auto fail = [&](const std::string& m) { throw_input_error(path, 0, m); };

    const std::string start = c->read_range(0, std::min<std::uint64_t>(c->m_file_size, 12));
    if (start.size() < 8 || std::memcmp(start.data(), kMagic, 8) != 0) {
        if (!start.empty() && start[0] == '{')
            fail(
                "this is a JSON cache (for inspection only); write a binary cache with "
                "'iamatree simulate SCENE' (--format binary)");
        fail("not an iamatree cache (expected the magic IATCACHE)");
    }
    if (start.size() < 12) fail("truncated cache (12-byte header incomplete)");
    std::uint32_t version;
    std::memcpy(&version, start.data() + 8, 4);
    if (version != kCacheVersion) fail(version_problem(version));

    const std::string truncated = "truncated cache (no end marker); re-run 'iamatree simulate'";
    if (c->m_file_size < 12 + kTrailerBytes) fail(truncated);
    const std::string tail = c->read_range(c->m_file_size - kTrailerBytes, kTrailerBytes);
    if (std::memcmp(tail.data(), kTrailer, 8) != 0) fail(truncated);
    Reader t(tail, path, c->m_file_size - kTrailerBytes);
    t.get<std::uint64_t>();
    const auto header_size = t.get<std::uint64_t>(), index_offset = t.get<std::uint64_t>(),
               sum = t.get<std::uint64_t>();
    const std::uint64_t index_end = c->m_file_size - kTrailerBytes;
    if (header_size < 12 || header_size > index_offset || index_offset > index_end)
        fail("corrupt cache (header size or index offset out of range)");
    const std::string head = c->read_range(0, header_size);
    const std::string index = c->read_range(index_offset, index_end - index_offset);
    if (fnv1a(index, fnv1a(head)) != sum) fail("corrupt cache (header or index checksum mismatch)");

    Reader h(head, path, 0);
    h.get<std::uint64_t>();
    h.get<std::uint32_t>();
    const std::uint32_t frames = get_header(h, c->m_header);
    if (!h.at_end()) fail("corrupt cache (header size)");
    if (index.size() != std::uint64_t{frames} * kIndexEntryBytes)
        fail("corrupt cache (the index has " + std::to_string(index.size()) + " bytes for " +
             std::to_string(frames) + " frames)");
    Reader ir(index, path, index_offset);
    std::uint64_t previous_end = header_size;
    for (std::uint32_t i = 0; i < frames; ++i) {
        IndexEntry e{};
        e.states_offset = ir.get<std::uint64_t>();
        e.births_offset = ir.get<std::uint64_t>();
        e.births_end = ir.get<std::uint64_t>();
        e.states_sum = ir.get<std::uint64_t>();
        e.births_sum = ir.get<std::uint64_t>();
        if (e.states_offset != previous_end || e.births_offset < e.states_offset ||
            e.births_end < e.births_offset || e.births_end > index_offset)
            fail("corrupt cache (frame " + std::to_string(i) + "'s offsets out of range)");
        previous_end = e.births_end;
        c->m_index.push_back(e);
    }
    return c;
}

FrameState CacheReader::state(int frame) const {
    if (frame < 0 || frame >= frame_count())
        throw_input_error(m_path, 0,
                          "frame " + std::to_string(frame) + " is not in the cache (frames 0-" +
                              std::to_string(frame_count() - 1) + ")");
    std::lock_guard<std::mutex> lock(m_mutex);
    const std::size_t trees = m_header.trees.size();
    auto checked = [&](std::uint64_t from, std::uint64_t to, std::uint64_t sum, int f,
                       const char* what) {
        std::string b = read_range(from, to - from);
        if (fnv1a(b) != sum)
            throw_input_error(m_path, 0,
                              "corrupt cache (checksum mismatch in frame " + std::to_string(f) +
                                  "'s " + what + ", bytes " + std::to_string(from) + "-" +
                                  std::to_string(to) + ")");
        return b;
    };
    const IndexEntry& e = m_index[static_cast<std::size_t>(frame)];
    const std::string sb = checked(e.states_offset, e.births_offset, e.states_sum, frame, "states");
    Reader r(sb, m_path, e.states_offset);
    FrameState out;
    out.frame = r.get<std::int32_t>();
    out.time_s = r.get<double>();
    out.step = r.get<std::int64_t>();
    const auto first = r.get<std::uint32_t>();
    const auto count = r.get<std::uint32_t>();
    if (count != trees || first > static_cast<std::uint32_t>(frame) || out.frame != frame)
        r.fail("corrupt cache (frame " + std::to_string(frame) + "'s record header)");
    r.need(count * kCacheTreeStateBytes);
    for (std::uint32_t i = 0; i < count; ++i) out.trees.push_back(get_tree_state(r));
    const auto instants = r.get<std::uint32_t>();
    if (instants > 64) r.fail("corrupt cache (frame " + std::to_string(frame) + "'s shutter)");
    r.need(instants * (kCacheShutterInstantBytes + count * kCacheTreeStateBytes));
    for (std::uint32_t k = 0; k < instants; ++k) {
        ShutterState s;
        s.time_s = r.get<double>();
        for (std::uint32_t i = 0; i < count; ++i) s.trees.push_back(get_tree_state(r));
        out.shutter.push_back(std::move(s));
    }
    if (!r.at_end()) r.fail("corrupt cache (frame " + std::to_string(frame) + "'s states size)");

    const double dt = 1.0 / m_header.rate_hz;
    for (std::uint32_t g = first; g <= static_cast<std::uint32_t>(frame); ++g) {
        const IndexEntry& eg = m_index[g];
        const std::string bb =
            checked(eg.births_offset, eg.births_end, eg.births_sum, static_cast<int>(g), "births");
        Reader br(bb, m_path, eg.births_offset);
        std::vector<std::vector<LeafBirth>> births(trees);
        for (auto& tree : births) {
            const auto n = br.get<std::uint32_t>();
            br.need(std::uint64_t{n} * kCacheBirthBytes);
            tree.reserve(n);
            for (std::uint32_t i = 0; i < n; ++i) tree.push_back(get_birth(br));
        }
        if (!br.at_end()) br.fail("corrupt cache (frame " + std::to_string(g) + "'s births size)");
        add_live_leaves(births, dt, out);
    }
    return out;
}

// -------------------------------------------------------------------------------------- JSON

namespace {
nlohmann::json j3(const Vec3& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
nlohmann::json j3(const Vec3f& v) { return nlohmann::json::array({v.x, v.y, v.z}); }
nlohmann::json json_value(const Vec3& v) { return j3(v); }
nlohmann::json json_value(double v) { return v; }
}  // namespace

void write_cache_json(const CacheHeader& d, const FrameSource& source, const std::string& path) {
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
    for (int n = 0; n < source.frame_count(); ++n) {
        const FrameState f = source.state(n);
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

namespace {
bool ok(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
}  // namespace

bool all_finite(const LeafState& l) {
    return ok(l.position) && ok(l.velocity) && std::isfinite(l.size) && std::isfinite(l.age_s);
}

bool all_finite(const FrameState& f) {
    for (const TreeState& t : f.trees) {
        for (const Vec3& p : t.particles)
            if (!ok(p)) return false;
        for (const Vec3& v : t.velocities)
            if (!ok(v)) return false;
        for (const SplineState& s : t.splines)
            if (!ok(s.p0) || !ok(s.m0) || !ok(s.p1) || !ok(s.m1)) return false;
        for (const LeafState& l : t.leaves)
            if (!all_finite(l)) return false;
    }
    return true;
}

}  // namespace iamatree::sim

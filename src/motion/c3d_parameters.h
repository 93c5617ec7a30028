#pragma once
// The C3D parameter section: groups and typed, dimensioned parameters, decoded to host order.
// Layout (c3d.org "The C3D file format", ch. 3): a 4-byte section header (byte 3 = processor
// 83 + {1 Intel, 2 DEC, 3 MIPS}) then records
//   int8 name_len (negative = locked), int8 id (negative = group, positive = parameter of group
//   |id|), name, int16 offset to the next record (0 = last), then
//   group:     uint8 desc_len, description
//   parameter: int8 type (-1 char, 1 byte, 2 int16, 4 float), uint8 ndims, uint8 dims[ndims],
//              data (prod(dims) x |type| bytes, first dimension fastest), uint8 desc_len, desc.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace iamatree::motion {

enum class C3dProcessor { Intel = 84, Dec = 85, Mips = 86 };
std::string_view processor_name(C3dProcessor p);  // "intel", "dec", "mips"

// Reads numbers of one processor format from raw bytes (no bounds checks: callers check).
struct C3dDecoder {
    C3dProcessor processor = C3dProcessor::Intel;
    std::int16_t int16(const unsigned char* p) const;
    std::uint16_t uint16(const unsigned char* p) const {
        return static_cast<std::uint16_t>(int16(p));
    }
    float float32(const unsigned char* p) const;
};

struct C3dParameter {
    std::string group;  // upper-case group name
    std::string name;   // upper-case parameter name
    std::string description;
    int type = 0;                   // -1 char, 1 byte, 2 int16, 4 float
    std::vector<int> dims;          // empty = scalar
    std::vector<double> numbers;    // numeric types, decoded (int16 signed, byte signed)
    std::vector<std::int32_t> raw;  // int16 as stored (for unsigned reinterpretation)
    std::string chars;              // type -1: all characters, first dimension fastest
    bool locked = false;
    std::int64_t offset = 0;  // byte offset of the record in the file

    std::size_t count() const;  // number of elements (strings: number of strings)
    // Element i as a number; int16 read as unsigned when `as_unsigned` (counts above 32767).
    double number(std::size_t i = 0, bool as_unsigned = false) const;
    // Type -1: the strings (dims[0] characters each), trailing blanks and NULs trimmed.
    std::vector<std::string> strings() const;
    std::string string() const;  // first string or ""
};

struct C3dGroup {
    int id = 0;
    std::string name;
    std::string description;
    bool locked = false;
};

struct C3dParameterSection {
    C3dProcessor processor = C3dProcessor::Intel;
    int declared_blocks = 0;  // byte 2 of the section header
    std::vector<C3dGroup> groups;
    std::vector<C3dParameter> parameters;

    const C3dParameter* find(std::string_view group, std::string_view name) const;
    bool has_group(std::string_view group) const;
};

// Throws an input error "FILE: byte OFFSET: message" (C3D errors always name the offset).
[[noreturn]] void fail_at(const std::string& file, std::size_t offset, const std::string& message);

// Parses the parameter section starting at byte `start` of `bytes`. Throws an input error
// (file, byte offset, field) on anything out of bounds or absurd.
C3dParameterSection parse_c3d_parameters(std::string_view bytes, std::size_t start,
                                         const std::string& file);

}  // namespace iamatree::motion

// Test support: the fields of the structs in idl/deckhand.idl, read from the IDL file itself
// (an independent route to the message layout, not the generated code), flattened to member
// paths ("stamp.step", "wheels[1].tire_state[2]") in declaration order, and a CDR writer that
// fills a sample field by field in that order (so a test can set a field by its IDL name).
// Handles what deckhand.idl uses: modules, consts, enums, @annotations, nested structs,
// fixed arrays, bounded strings, (unsigned) long (long), double, boolean.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace deckhand::test {

enum class IdlKind { kUInt32, kUInt64, kInt32, kInt64, kDouble, kBoolean, kString, kEnum };

struct IdlLeaf {
  std::string path;  // flattened member path
  IdlKind kind;
};

class IdlFile {
 public:
  explicit IdlFile(const std::string& path);  // throws std::runtime_error naming the line
  bool has_struct(const std::string& name) const { return structs_.count(name) != 0; }
  // The leaves of `name`, nested structs and arrays expanded, in declaration (= CDR) order.
  std::vector<IdlLeaf> leaves(const std::string& name) const;
  // Bytes of a CDR (CORBA, native endian) serialization of struct `name` whose doubles are
  // value(path) and every other leaf 0 / false / "" (integers: step(path)).
  std::vector<char> cdr(const std::string& name, const std::function<double(const std::string&)>& value,
                        const std::function<std::uint64_t(const std::string&)>& integer) const;

 private:
  struct Member {
    std::string type;
    std::string name;
    std::size_t count;  // 1, or the array length
  };
  void expand(const std::string& type, const std::string& prefix, std::vector<IdlLeaf>& out) const;
  std::map<std::string, std::vector<Member>> structs_;
  std::vector<std::string> enums_;
};

}  // namespace deckhand::test

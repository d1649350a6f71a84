#include "idl_fields.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>
#include <stdexcept>

namespace deckhand::test {
namespace {

std::string strip_comments(const std::string& text) {
  std::string out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto c = line.find("//");
    out += (c == std::string::npos ? line : line.substr(0, c)) + "\n";
  }
  return out;
}

std::string trim(std::string s) {
  s = std::regex_replace(s, std::regex("@\\w+"), " ");  // annotations: @final, @key
  s = std::regex_replace(s, std::regex("\\s+"), " ");
  const auto a = s.find_first_not_of(' ');
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(' ') - a + 1);
}

}  // namespace

IdlFile::IdlFile(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error("cannot read " + path);
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string text = strip_comments(ss.str());
  const std::regex enum_re("enum\\s+(\\w+)\\s*\\{");
  for (std::sregex_iterator it(text.begin(), text.end(), enum_re), end; it != end; ++it) enums_.push_back((*it)[1]);
  const std::regex struct_re("struct\\s+(\\w+)\\s*\\{([^}]*)\\}");
  const std::regex member_re("^(.+)\\s+(\\w+)\\s*(\\[\\s*(\\d+)\\s*\\])?$");
  for (std::sregex_iterator it(text.begin(), text.end(), struct_re), end; it != end; ++it) {
    std::vector<Member> members;
    std::istringstream body((*it)[2].str());
    std::string statement;
    while (std::getline(body, statement, ';')) {
      const std::string s = trim(statement);
      if (s.empty()) continue;
      std::smatch m;
      if (!std::regex_match(s, m, member_re)) throw std::runtime_error(path + ": cannot read member '" + s + "'");
      members.push_back({trim(m[1]), m[2], m[4].matched ? std::stoul(m[4]) : 1u});
    }
    structs_[(*it)[1]] = members;
  }
}

void IdlFile::expand(const std::string& type, const std::string& prefix, std::vector<IdlLeaf>& out) const {
  for (const Member& m : structs_.at(type)) {
    for (std::size_t i = 0; i < m.count; ++i) {
      const std::string path = prefix + m.name + (m.count > 1 ? "[" + std::to_string(i) + "]" : "");
      if (structs_.count(m.type)) {
        expand(m.type, path + ".", out);
        continue;
      }
      IdlKind kind;
      if (m.type == "unsigned long") kind = IdlKind::kUInt32;
      else if (m.type == "unsigned long long") kind = IdlKind::kUInt64;
      else if (m.type == "long") kind = IdlKind::kInt32;
      else if (m.type == "long long") kind = IdlKind::kInt64;
      else if (m.type == "double") kind = IdlKind::kDouble;
      else if (m.type == "boolean") kind = IdlKind::kBoolean;
      else if (m.type.rfind("string", 0) == 0) kind = IdlKind::kString;
      else if (std::find(enums_.begin(), enums_.end(), m.type) != enums_.end()) kind = IdlKind::kEnum;
      else throw std::runtime_error("IDL type not handled by the test reader: " + m.type);
      out.push_back({path, kind});
    }
  }
}

std::vector<IdlLeaf> IdlFile::leaves(const std::string& name) const {
  std::vector<IdlLeaf> out;
  expand(name, "", out);
  return out;
}

std::vector<char> IdlFile::cdr(const std::string& name, const std::function<double(const std::string&)>& value,
                               const std::function<std::uint64_t(const std::string&)>& integer) const {
  std::vector<char> bytes(1 << 16);
  eprosima::fastcdr::FastBuffer buffer(bytes.data(), bytes.size());
  eprosima::fastcdr::Cdr c(buffer);
  for (const IdlLeaf& leaf : leaves(name)) {
    switch (leaf.kind) {
      case IdlKind::kUInt32: c << static_cast<std::uint32_t>(integer(leaf.path)); break;
      case IdlKind::kUInt64: c << static_cast<std::uint64_t>(integer(leaf.path)); break;
      case IdlKind::kInt32: c << static_cast<std::int32_t>(integer(leaf.path)); break;
      case IdlKind::kInt64: c << static_cast<std::int64_t>(integer(leaf.path)); break;
      case IdlKind::kDouble: c << value(leaf.path); break;
      case IdlKind::kBoolean: c << false; break;
      case IdlKind::kString: c << std::string(); break;
      case IdlKind::kEnum: c << static_cast<std::uint32_t>(0); break;
    }
  }
  bytes.resize(c.getSerializedDataLength());
  return bytes;
}

}  // namespace deckhand::test

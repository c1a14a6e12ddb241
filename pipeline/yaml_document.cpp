#include "radreg/pipeline/yaml_document.hpp"

#include <yaml-cpp/eventhandler.h>

#include <filesystem>
#include <fstream>

namespace radreg::pipeline {
namespace {

// Counts a stream's documents and notes where the second one starts; builds nothing.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  int second_line = 0;  // 1-based
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_line = mark.line + 1;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The number of documents in `text`, counting no further than 2. yaml-cpp 0.7's LoadAll loops
// forever (allocating a null document per turn) when a token it cannot place, such as a ','
// at flow level 0, follows a document: the parser reports a new document on every call
// without consuming anything (jbeder/yaml-cpp#1040, fixed upstream by #1319; every hang
// fuzz_scenario found). Asking for at most two documents bounds that loop, and a stray
// token then shows as the second document it is.
int countDocuments(const std::string& text, int& second_line) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (counter.documents < 2 && parser.HandleNextDocument(counter)) {
  }
  second_line = counter.second_line;
  return counter.documents;
}

// A JSON document (its first character a brace) is held to JSON: a comma before a closing
// bracket, which YAML's flow style lets pass, is refused with its line.
void checkJsonCommas(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return;
  bool in_string = false, escaped = false;
  std::size_t line = 1, comma_line = 0;
  bool comma = false;
  for (const char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    if ((c == '}' || c == ']') && comma)
      throw InputError("(file)",
                       source + ":" + std::to_string(comma_line) +
                           ": a comma before a closing bracket is not JSON",
                       InputError::Verbatim{});
    comma = c == ',';
    if (comma) comma_line = line;
    if (c == '"') in_string = true;
  }
}

}  // namespace

YAML::Node loadDocument(const std::string& text, const std::string& source, YamlReader& rd) {
  checkJsonCommas(text, source);
  if (text.size() > kMaxDocumentBytes)
    throw InputError("(file)",
                     source + ": is " + std::to_string(text.size()) +
                         " bytes; a scenario or sites file may have at most " +
                         std::to_string(kMaxDocumentBytes),
                     InputError::Verbatim{});
  // YAML is UTF-8 text with no control characters but tab and line breaks, and a scenario needs
  // no directives; yaml-cpp has looped forever on all three (fuzz_scenario): refused here.
  {
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c == '\n') ++line;
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
        throw InputError("(file)",
                         source + ":" + std::to_string(line) +
                             ": not valid YAML/JSON: a control character (code " +
                             std::to_string(c) + ")",
                         InputError::Verbatim{});
      if (c >= 0x80) {  // a UTF-8 sequence: lead byte, then 1-3 continuation bytes
        const int more = c >= 0xc2 && c <= 0xdf   ? 1
                         : c >= 0xe0 && c <= 0xef ? 2
                         : c >= 0xf0 && c <= 0xf4 ? 3
                                                  : -1;
        bool ok = more > 0 && i + static_cast<std::size_t>(more) < text.size() + 1;
        for (int k = 1; ok && k <= more; ++k)
          ok = i + static_cast<std::size_t>(k) < text.size() &&
               (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xc0) == 0x80;
        if (!ok)
          throw InputError("(file)",
                           source + ":" + std::to_string(line) +
                               ": not valid YAML/JSON: not UTF-8 text (byte " + std::to_string(c) +
                               ")",
                           InputError::Verbatim{});
        i += static_cast<std::size_t>(more);
        continue;
      }
      if (c == '%' && (i == 0 || text[i - 1] == '\n'))
        throw InputError("(file)",
                         source + ":" + std::to_string(line) +
                             ": a YAML directive ('%' at the start of a line); a scenario has none",
                         InputError::Verbatim{});
    }
  }
  YAML::Node root;
  try {
    int second_line = 0;
    if (countDocuments(text, second_line) > 1)
      throw InputError("(file)",
                       source + ":" + std::to_string(second_line) +
                           ": holds more than one document (a second YAML document, text after "
                           "the JSON value, or a stray ','); a scenario is one document",
                       InputError::Verbatim{});
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(
        "(file)",
        source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML/JSON: " + e.msg,
        InputError::Verbatim{});
  }
  if (!root.IsDefined() || root.IsNull()) rd.error(root, "(file)", "is empty");
  rd.limitVisits(text.size());
  rd.checkTree(root, "");
  return root;
}

std::string readDocumentFile(const std::string& path, const char* what) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st))
    throw InputError("(file)", path + ": is a folder, not a " + what + " file",
                     InputError::Verbatim{});
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError("(file)", path + ": is not a regular file", InputError::Verbatim{});
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("(file)", path + ": cannot open the " + std::string(what) + " file",
                     InputError::Verbatim{});
  if (std::filesystem::file_size(path, ec) > kMaxDocumentBytes && !ec)
    throw InputError("(file)",
                     path + ": is larger than " + std::to_string(kMaxDocumentBytes) +
                         " bytes, the most a " + what + " file may have",
                     InputError::Verbatim{});
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void rethrowAtLine(const YAML::Node& root, const std::string& source, const InputError& e) {
  const YAML::Node at = YamlReader::resolve(root, e.field());
  std::string where = source;
  if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
  throw InputError(e.field(), where + ": " + e.what(), InputError::Verbatim{});
}

}  // namespace radreg::pipeline

#include "server/backends/naoqi_dds_config.hpp"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace naoxcs::server {
namespace {

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream text;
  if (in) text << in.rdbuf();
  return text.str();
}

std::string StripComments(std::string xml) {
  for (std::size_t open = xml.find("<!--"); open != std::string::npos; open = xml.find("<!--")) {
    const std::size_t close = xml.find("-->", open);
    xml.erase(open, close == std::string::npos ? std::string::npos : close + 3 - open);
  }
  return xml;
}

// Cyclone's expansion of ${NAME} and ${NAME:-default} (the forms naoxcs's configs use).
std::string Expand(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::size_t close = text.find('}', i);
    if (text.compare(i, 2, "${") != 0 || close == std::string::npos) {
      out += text[i];
      continue;
    }
    const std::string inner = text.substr(i + 2, close - i - 2);
    const std::size_t dash = inner.find(":-");
    const std::string name = inner.substr(0, dash);
    const char* value = std::getenv(name.c_str());
    if (value != nullptr && *value != '\0') {
      out += value;
    } else if (dash != std::string::npos) {
      out += Expand(inner.substr(dash + 2));
    }
    i = close;
  }
  return out;
}

std::string Trim(const std::string& text) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t\r\n") - first + 1);
}

std::string TagIn(const std::string& xml) {
  std::string tag;  // the last one wins, as in Cyclone's merge of several configurations
  const std::string text = StripComments(xml);
  for (std::size_t open = text.find("<Tag>"); open != std::string::npos;
       open = text.find("<Tag>", open + 1)) {
    const std::size_t close = text.find("</Tag>", open);
    if (close == std::string::npos) break;
    tag = Trim(Expand(text.substr(open + 5, close - open - 5)));
  }
  return tag;
}

}  // namespace

std::string DiscoveryTag(std::string_view uri) {
  std::string tag;
  const std::string all(uri);
  std::size_t begin = 0;
  while (begin <= all.size()) {
    // Inline XML is taken whole: its text may itself contain commas.
    const std::string rest = Trim(all.substr(begin));
    if (!rest.empty() && rest.front() == '<') {
      if (std::string found = TagIn(rest); !found.empty()) tag = found;
      break;
    }
    std::size_t end = all.find(',', begin);
    if (end == std::string::npos) end = all.size();
    std::string item = Trim(all.substr(begin, end - begin));
    if (item.rfind("file://", 0) == 0) item.erase(0, 7);
    if (!item.empty()) {
      if (std::string found = TagIn(ReadFile(Expand(item))); !found.empty()) tag = found;
    }
    begin = end + 1;
  }
  return tag;
}

void RequireUntaggedDiscovery() {
  const char* uri = std::getenv("CYCLONEDDS_URI");
  if (uri == nullptr) return;
  const std::string tag = DiscoveryTag(uri);
  if (tag.empty()) return;
  throw std::runtime_error(
      "the DDS configuration (CYCLONEDDS_URI=" + std::string(uri) + ") sets the discovery tag '" +
      tag +
      "', and a tagged participant never discovers naoqi_driver (a ROS 2 node has no tag); run "
      "with --dds-config config/cyclonedds-network.xml (and NAOXCS_DDS_INTERFACE set to the "
      "interface that reaches the robot), on the server and every client");
}

}  // namespace naoxcs::server

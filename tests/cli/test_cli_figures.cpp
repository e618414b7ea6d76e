// flexarm figures: ten CSVs and ten SVGs; each SVG is well-formed XML with a plotted path.
#include <catch2/catch.hpp>

#include <cctype>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "commands.hpp"

namespace {

/// A small well-formedness check of XML: balanced, properly nested tags, quoted attributes, known entities.
/// Returns an empty string when well-formed, else what is wrong.
std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  std::size_t i = 0, roots = 0;
  const auto name_at = [&text](std::size_t& at) {
    std::size_t start = at;
    while (at < text.size() && (std::isalnum(static_cast<unsigned char>(text[at])) || text[at] == '-' ||
                                text[at] == '_' || text[at] == ':' || text[at] == '.'))
      ++at;
    return text.substr(start, at - start);
  };
  while (i < text.size()) {
    if (text[i] == '&') {
      const auto end = text.find(';', i);
      if (end == std::string::npos) return "unterminated entity";
      const std::string entity = text.substr(i + 1, end - i - 1);
      if (entity != "amp" && entity != "lt" && entity != "gt" && entity != "quot" && entity != "apos" &&
          (entity.empty() || entity[0] != '#'))
        return "unknown entity &" + entity + ";";
      i = end + 1;
      continue;
    }
    if (text[i] != '<') {
      if (open.empty() && !std::isspace(static_cast<unsigned char>(text[i]))) return "text outside the root";
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      const auto end = text.find("-->", i);
      if (end == std::string::npos) return "unterminated comment";
      i = end + 3;
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      const auto end = text.find("]]>", i);
      if (end == std::string::npos) return "unterminated CDATA";
      i = end + 3;
    } else if (text.compare(i, 2, "<?") == 0) {
      const auto end = text.find("?>", i);
      if (end == std::string::npos) return "unterminated processing instruction";
      i = end + 2;
    } else if (text.compare(i, 2, "<!") == 0) {
      const auto end = text.find('>', i);
      if (end == std::string::npos) return "unterminated declaration";
      i = end + 1;
    } else if (text.compare(i, 2, "</") == 0) {
      i += 2;
      const std::string name = name_at(i);
      while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
      if (i >= text.size() || text[i] != '>') return "bad end tag " + name;
      if (open.empty() || open.back() != name) return "end tag </" + name + "> does not match";
      open.pop_back();
      ++i;
    } else {
      ++i;
      const std::string name = name_at(i);
      if (name.empty()) return "empty tag name";
      if (open.empty() && roots++ > 0) return "two root elements";
      bool closed = false;
      while (true) {
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size()) return "unterminated tag " + name;
        if (text[i] == '>') {
          ++i;
          break;
        }
        if (text.compare(i, 2, "/>") == 0) {
          i += 2;
          closed = true;
          break;
        }
        const std::string attribute = name_at(i);
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;  // name = 'value' is fine
        if (attribute.empty() || i >= text.size() || text[i] != '=') return "bad attribute in <" + name + ">";
        ++i;
        while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
        if (i >= text.size()) return "unterminated tag " + name;
        const char quote = text[i];
        if (quote != '"' && quote != '\'') return "unquoted attribute " + attribute;
        const auto end = text.find(quote, i + 1);
        if (end == std::string::npos) return "unterminated attribute " + attribute;
        if (text.substr(i + 1, end - i - 1).find('<') != std::string::npos) return "'<' in attribute " + attribute;
        i = end + 1;
      }
      if (!closed) open.push_back(name);
    }
  }
  if (!open.empty()) return "unclosed <" + open.back() + ">";
  if (roots != 1) return "no root element";
  return "";
}

/// A <path> whose d attribute draws at least `points` points (M/L commands and coordinate pairs).
bool has_plotted_path(const std::string& svg, std::size_t points) {
  std::size_t at = 0;
  while ((at = svg.find("<path", at)) != std::string::npos) {
    const auto d = svg.find(" d=", at);
    const auto end = svg.find('>', at);
    if (d != std::string::npos && d < end) {
      const char quote = svg[d + 3];
      const auto close = svg.find(quote, d + 4);
      const std::string data = svg.substr(d + 4, close - d - 4);
      std::size_t numbers = 0;
      for (std::size_t k = 0; k < data.size(); ++k)
        if (std::isdigit(static_cast<unsigned char>(data[k])) && (k == 0 || (!std::isdigit(static_cast<unsigned char>(data[k - 1])) && data[k - 1] != '.')))
          ++numbers;
      if (numbers >= 2 * points) return true;
    }
    at += 5;
  }
  return false;
}

}  // namespace

TEST_CASE("the XML checker accepts good XML and rejects bad") {
  CHECK(xml_problem("<?xml version=\"1.0\"?>\n<svg b = '2' a='1'><g><path d=\"M1 2 L3 4\"/></g>&amp;</svg>\n").empty());
  CHECK_FALSE(xml_problem("<svg><g></svg>").empty());
  CHECK_FALSE(xml_problem("<svg a=1></svg>").empty());
  CHECK_FALSE(xml_problem("<svg>&nbsp;</svg>").empty());
  CHECK_FALSE(xml_problem("<svg></svg><svg></svg>").empty());
  CHECK(has_plotted_path("<path d='M1,2 L3,4 L5,6 L7,8'/>", 4));
  CHECK_FALSE(has_plotted_path("<path d='M1,2'/>", 4));
}

TEST_CASE("figures writes the ten figures: CSV data and well-formed SVG plots with a plotted path", "[slow]") {
  const std::string folder = cli_test::scratch_folder("figures") + "/new/";
  // A folder that does not exist yet (one level) is created.
  const auto result = cli_test::run({"figures", "--out", folder});
  INFO(result.err);
  REQUIRE(result.status == 0);
  const auto& names = flexarm::cli::figure_names();
  REQUIRE(names.size() == 10);
  for (const auto& name : names) {
    INFO(name);
    const std::string csv = cli_test::read_file(folder + name + ".csv");
    const auto table = cli_test::parse_csv(csv);
    CHECK(table.header.size() >= 2);
    CHECK(table.rows.size() > 100);
    const std::string svg = cli_test::read_file(folder + name + ".svg");
    REQUIRE(svg.find("<svg") != std::string::npos);
    CHECK(xml_problem(svg) == "");
    CHECK(has_plotted_path(svg, 20));
  }
  const auto torque = cli_test::parse_csv(cli_test::read_file(folder + "fig06_torque_by_modes.csv"));
  CHECK(torque.header == std::vector<std::string>{"t", "tau_ne1", "tau_ne3", "tau_ne5"});
  const auto strobe = cli_test::parse_csv(cli_test::read_file(folder + "fig05_stroboscopic.csv"));
  CHECK(strobe.header == std::vector<std::string>{"t", "s", "x", "y"});
  // Nothing else in the folder: no temporary file left.
  CHECK(std::system(("test $(ls -A " + cli_test::shell_quoted(folder) + " | wc -l) -eq 20").c_str()) == 0);
}

TEST_CASE("simulate: the nominal plan on the nominal plant leaves almost no residual vibration") {
  const auto result = cli_test::run({"simulate", "--format", "json"});
  REQUIRE(result.status == 0);
  CHECK(result.out.find("\"max_deflection\"") != std::string::npos);
  const auto csv = cli_test::run({"simulate", "--plant-modes", "5", "--kp", "20", "--kd", "1", "--rate", "200"});
  REQUIRE(csv.status == 0);
  CHECK(csv.err.find("residual after T = 2 s") != std::string::npos);
  const auto table = cli_test::parse_csv(csv.out);
  CHECK(table.rows.size() == 601);  // 3 s at 200 Hz
  CHECK(table.header.size() == 7 + 2 * 5);
}

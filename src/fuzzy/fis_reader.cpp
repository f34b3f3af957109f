// MATLAB's FIS format, read as fuzzylite 6 imports it (its command line is the oracle: `fuzzylite -i F.fis
// -if fis -of fll`): the file is checked section by section, with file:line:column for every problem, then
// written as the FLL it stands for and read by the FLL reader, whose checks it passes too.
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzygait/fuzzy/fis.hpp"
#include "fuzzygait/fuzzy/fll.hpp"

namespace fuzzygait::fuzzy {
namespace {

struct Value {
  std::string text;  // as written after '=', trimmed
  std::size_t line = 0, column = 0;
};

struct Section {
  std::string name;  // System, Input1, Output2, Rules
  std::size_t line = 0;
  std::map<std::string, Value> keys;
  std::vector<Value> lines;  // [Rules]: one per rule
};

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

// MATLAB's shapes and fuzzylite's additions, with the order of their parameters in FLL (index into the FIS
// list): gaussmf [sigma c] is Gaussian c sigma.
struct Shape {
  const char* fis;
  const char* fll;
  std::vector<int> order;  // empty: the same order, any count (checked by the FLL reader)
};
const std::array kShapes{
    Shape{"trimf", "Triangle", {}},          Shape{"trapmf", "Trapezoid", {}},
    Shape{"gaussmf", "Gaussian", {1, 0}},    Shape{"gauss2mf", "GaussianProduct", {1, 0, 3, 2}},
    Shape{"gbellmf", "Bell", {2, 0, 1}},     Shape{"sigmf", "Sigmoid", {1, 0}},
    Shape{"dsigmf", "SigmoidDifference", {1, 0, 2, 3}}, Shape{"psigmf", "SigmoidProduct", {1, 0, 2, 3}},
    Shape{"pimf", "PiShape", {}},            Shape{"smf", "SShape", {}},
    Shape{"zmf", "ZShape", {}},              Shape{"constant", "Constant", {}},
    Shape{"linear", "Linear", {}},           Shape{"rampmf", "Ramp", {}},
    Shape{"rectmf", "Rectangle", {}},        Shape{"spikemf", "Spike", {}},
    Shape{"cosinemf", "Cosine", {}},         Shape{"concavemf", "Concave", {}},
    Shape{"discretemf", "Discrete", {}},     Shape{"binarymf", "Binary", {}},
};

const std::map<std::string, std::string> kTNorms{
    {"", "none"}, {"min", "Minimum"}, {"prod", "AlgebraicProduct"}, {"bounded_difference", "BoundedDifference"},
    {"drastic_product", "DrasticProduct"}, {"einstein_product", "EinsteinProduct"},
    {"hamacher_product", "HamacherProduct"}, {"nilpotent_minimum", "NilpotentMinimum"}};
const std::map<std::string, std::string> kSNorms{
    {"", "none"}, {"max", "Maximum"}, {"probor", "AlgebraicSum"}, {"sum", "UnboundedSum"},
    {"bounded_sum", "BoundedSum"}, {"drastic_sum", "DrasticSum"}, {"einstein_sum", "EinsteinSum"},
    {"hamacher_sum", "HamacherSum"}, {"nilpotent_maximum", "NilpotentMaximum"}, {"normalized_sum", "NormalizedSum"}};
const std::map<std::string, std::string> kDefuzzifiers{
    {"", "none"}, {"centroid", "Centroid 100"}, {"bisector", "Bisector 100"}, {"mom", "MeanOfMaximum 100"},
    {"lom", "LargestOfMaximum 100"}, {"som", "SmallestOfMaximum 100"}, {"wtaver", "WeightedAverage Automatic"},
    {"wtsum", "WeightedSum Automatic"}};

// A name FLL reads, as fuzzylite makes one: only letters, digits, `_` and `.` kept (MATLAB's Food-Quality is
// FoodQuality).
std::string valid_name(const std::string& name) {
  std::string out;
  for (char c : name)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.') out += c;
  return out.empty() ? "unnamed" : out;
}

std::string names_of(const std::map<std::string, std::string>& m) {
  std::string out;
  for (const auto& [k, v] : m)
    if (!k.empty()) out += (out.empty() ? "" : ", ") + k;
  return out;
}

class Reader {
 public:
  Reader(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  Result<Engine> run() {
    split();
    if (!problems_.empty()) return problems_;
    translate();
    if (!problems_.empty()) return problems_;
    auto engine = read_fll(fll_.str(), file_);
    if (!engine) {
      // The FIS passed its own checks; what the FLL reader finds is named at the FIS line it came from.
      Diagnostics mapped;
      for (auto d : engine.errors()) {
        d.file = std::string(file_);
        d.line = d.line > 0 && d.line <= origin_.size() ? origin_[d.line - 1] : 0;
        d.column = 0;
        mapped.push_back(std::move(d));
      }
      return mapped;
    }
    return engine;
  }

 private:
  void error(std::size_t line, std::size_t column, std::string message) {
    problems_.push_back({std::string(file_), line, column, std::move(message)});
  }

  // Sections, their key=value lines and the rule lines; '#' and '%' start comments.
  void split() {
    std::istringstream in{std::string(text_)};
    std::string raw;
    for (std::size_t number = 1; std::getline(in, raw); ++number) {
      const std::string line = trim(raw);
      if (line.empty() || line[0] == '#' || line[0] == '%') continue;
      const std::size_t column = raw.find_first_not_of(" \t") + 1;
      if (line.front() == '[') {
        if (line.back() != ']') {
          error(number, column, "expected a section header such as [System], [Input1], [Output1] or [Rules]");
          continue;
        }
        sections_.push_back({line.substr(1, line.size() - 2), number, {}, {}});
        continue;
      }
      if (sections_.empty()) {
        error(number, column, "expected [System] before any key");
        return;
      }
      Section& s = sections_.back();
      if (s.name == "Rules") {
        s.lines.push_back({line, number, column});
        continue;
      }
      const auto eq = line.find('=');
      if (eq == std::string::npos || eq == 0) {
        error(number, column, "expected key=value");
        continue;
      }
      const std::string key = trim(line.substr(0, eq));
      if (s.keys.count(key)) {
        error(number, column, "key " + key + " given twice in [" + s.name + "]");
        continue;
      }
      s.keys[key] = {trim(line.substr(eq + 1)), number, column + eq + 1};
    }
  }

  const Section* find(const std::string& name) const {
    for (const auto& s : sections_)
      if (s.name == name) return &s;
    return nullptr;
  }

  // 'text' -> text; an unquoted value is refused.
  std::optional<std::string> quoted(const Section& s, const std::string& key, bool required = true) {
    const auto it = s.keys.find(key);
    if (it == s.keys.end()) {
      if (required) error(s.line, 0, "[" + s.name + "] has no " + key + "='...'");
      return std::nullopt;
    }
    const std::string& v = it->second.text;
    if (v.size() < 2 || v.front() != '\'' || v.back() != '\'') {
      error(it->second.line, it->second.column, key + ": expected a quoted text such as 'min', found " + v);
      return std::nullopt;
    }
    return v.substr(1, v.size() - 2);
  }

  std::optional<double> number(const Value& v, std::string_view what) {
    const auto n = parse_number(v.text);
    if (!n) error(v.line, v.column, std::string(what) + ": expected a number, found " + v.text);
    return n;
  }

  std::optional<long> count(const Section& s, const std::string& key, long most) {
    const auto it = s.keys.find(key);
    if (it == s.keys.end()) {
      error(s.line, 0, "[" + s.name + "] has no " + key + "=N");
      return std::nullopt;
    }
    const auto n = number(it->second, key);
    if (!n) return std::nullopt;
    if (!(*n >= 0 && *n <= static_cast<double>(most) && *n == std::floor(*n))) {
      error(it->second.line, it->second.column, key + ": expected a whole number from 0 to " + std::to_string(most));
      return std::nullopt;
    }
    return static_cast<long>(*n);
  }

  // [a b c] -> the numbers as written.
  std::optional<std::vector<std::string>> list(const Value& v, std::string_view what) {
    if (v.text.size() < 2 || v.text.front() != '[' || v.text.back() != ']') {
      error(v.line, v.column, std::string(what) + ": expected [numbers], found " + v.text);
      return std::nullopt;
    }
    std::istringstream in(v.text.substr(1, v.text.size() - 2));
    std::vector<std::string> items;
    for (std::string item; in >> item;) {
      if (!parse_number(item)) {
        error(v.line, v.column, std::string(what) + ": expected numbers, found " + item);
        return std::nullopt;
      }
      items.push_back(item);
    }
    return items;
  }

  std::string method(const Section& system, const std::string& key, const std::map<std::string, std::string>& names) {
    const auto name = quoted(system, key);
    if (!name) return "none";
    const auto it = names.find(*name);
    if (it == names.end()) {
      error(system.keys.at(key).line, system.keys.at(key).column,
            key + ": unknown method '" + *name + "'; expected one of " + names_of(names));
      return "none";
    }
    return it->second;
  }

  void emit(std::size_t fis_line, const std::string& line) {
    fll_ << line << "\n";
    origin_.push_back(fis_line);
  }

  bool flag(const Section& s, const std::string& key, bool fallback) {
    const auto it = s.keys.find(key);
    if (it == s.keys.end()) return fallback;
    const auto n = number(it->second, key);
    if (n && *n != 0.0 && *n != 1.0) error(it->second.line, it->second.column, key + ": expected 0 or 1");
    return n ? *n != 0.0 : fallback;
  }

  struct Variable {
    std::string name;
    std::vector<std::string> terms;
  };

  // [InputK] / [OutputK]: name, range, flags and terms, as FLL lines.
  std::optional<Variable> variable(const std::string& kind, long k, bool output, const std::string& aggregation,
                                   const std::string& defuzzifier) {
    const std::string section_name = kind + std::to_string(k);
    const Section* s = find(section_name);
    if (!s) {
      error(0, 0, "no [" + section_name + "] section: the [System] counts " + (output ? "outputs" : "inputs"));
      return std::nullopt;
    }
    Variable v;
    auto name = quoted(*s, "Name");
    if (name) name = valid_name(*name);
    const auto range = s->keys.find("Range");
    const auto mfs = count(*s, "NumMFs", 100000);
    if (!name || !mfs) return std::nullopt;
    v.name = *name;
    std::string range_text = "-inf inf";
    if (range != s->keys.end()) {
      const auto r = list(range->second, "Range");
      if (!r) return std::nullopt;
      if (r->size() != 2) {
        error(range->second.line, range->second.column, "Range: expected [minimum maximum]");
        return std::nullopt;
      }
      range_text = (*r)[0] + " " + (*r)[1];
    }
    emit(s->line, std::string(output ? "OutputVariable: " : "InputVariable: ") + v.name);
    emit(s->line, "  enabled: " + std::string(flag(*s, "Enabled", true) ? "true" : "false"));
    emit(range != s->keys.end() ? range->second.line : s->line, "  range: " + range_text);
    // fuzzylite reads LockRange for outputs only: an input's range does not clamp it in FIS.
    emit(s->line, "  lock-range: " + std::string(output && flag(*s, "LockRange", false) ? "true" : "false"));
    if (output) {
      emit(s->line, "  aggregation: " + aggregation);
      emit(s->line, "  defuzzifier: " + defuzzifier);
      std::string fallback = "nan";
      if (const auto d = s->keys.find("Default"); d != s->keys.end()) {
        if (number(d->second, "Default")) fallback = d->second.text;
      }
      emit(s->line, "  default: " + fallback);
      emit(s->line, "  lock-previous: " + std::string(flag(*s, "LockPrevious", false) ? "true" : "false"));
    }
    for (long m = 1; m <= *mfs; ++m) {
      const std::string key = "MF" + std::to_string(m);
      const auto it = s->keys.find(key);
      if (it == s->keys.end()) {
        error(s->line, 0, "[" + section_name + "] has NumMFs=" + std::to_string(*mfs) + " but no " + key);
        return std::nullopt;
      }
      auto term = membership(it->second, key);
      if (!term) return std::nullopt;
      v.terms.push_back(term->first);
      emit(it->second.line, "  term: " + term->first + " " + term->second);
    }
    for (const auto& [key, value] : s->keys) {
      const bool known = key == "Name" || key == "Range" || key == "NumMFs" || key == "Enabled" ||
                         (output && (key == "Default" || key == "LockPrevious" || key == "LockRange")) ||
                         (key.rfind("MF", 0) == 0 && key.size() > 2);
      if (!known) error(value.line, value.column, "unknown key " + key + " in [" + section_name + "]");
    }
    return v;
  }

  // MF3='name':'type',[parameters] -> (name, "Type parameters"); spaces around ':' and ',' as MATLAB writes them.
  std::optional<std::pair<std::string, std::string>> membership(const Value& v, const std::string& key) {
    const std::string& t = v.text;
    const auto bad = [&] {
      error(v.line, v.column, key + ": expected 'name':'type',[parameters], found " + t);
      return std::nullopt;
    };
    std::size_t at = 0;
    const auto quoted_at = [&](std::string& out) {
      while (at < t.size() && t[at] == ' ') ++at;
      if (at >= t.size() || t[at] != '\'') return false;
      const auto end = t.find('\'', at + 1);
      if (end == std::string::npos) return false;
      out = t.substr(at + 1, end - at - 1);
      at = end + 1;
      return true;
    };
    const auto expect = [&](char c) {
      while (at < t.size() && t[at] == ' ') ++at;
      if (at >= t.size() || t[at] != c) return false;
      ++at;
      return true;
    };
    std::string name, type;
    if (!quoted_at(name) || !expect(':')) return bad();
    const std::size_t type_column = v.column + at;
    if (!quoted_at(type) || !expect(',')) return bad();
    name = valid_name(name);
    const Value params{trim(t.substr(at)), v.line, v.column + at};
    if (type == "function") {
      if (params.text.size() < 2 || params.text.front() != '[' || params.text.back() != ']') {
        error(params.line, params.column, key + ": expected [formula] after 'function'");
        return std::nullopt;
      }
      return std::pair{name, "Function " + trim(params.text.substr(1, params.text.size() - 2))};
    }
    const Shape* shape = nullptr;
    for (const auto& s : kShapes)
      if (type == s.fis) shape = &s;
    if (!shape) {
      std::string known;
      for (const auto& s : kShapes) known += (known.empty() ? "" : ", ") + std::string(s.fis);
      error(v.line, type_column, key + ": unknown membership function '" + type + "'; expected one of " + known +
                                              " or function");
      return std::nullopt;
    }
    const auto values = list(params, key);
    if (!values) return std::nullopt;
    std::string out = shape->fll;
    if (!shape->order.empty() && values->size() != shape->order.size()) {
      error(params.line, params.column, key + ": '" + type + "' takes " + std::to_string(shape->order.size()) +
                                            " parameters, found " + std::to_string(values->size()));
      return std::nullopt;
    }
    for (std::size_t i = 0; i < values->size(); ++i)
      out += " " + (*values)[shape->order.empty() ? i : static_cast<std::size_t>(shape->order[i])];
    return std::pair{name, out};
  }

  // An index with fuzzylite's hedges in its fraction: .01 seldom, .05 somewhat, .2 very, .3 extremely, .4 very
  // very, .99 any; negative: not. 0: the variable takes no part.
  std::optional<std::string> proposition(const std::string& item, const Variable& v, const Value& at) {
    const auto n = parse_number(item);
    if (!n) {
      error(at.line, at.column, "rule: expected a term's index, found " + item);
      return std::nullopt;
    }
    const double a = std::abs(*n);
    const double whole = std::floor(a + 1e-9);
    const long index = static_cast<long>(whole);
    const long hundredths = std::lround((a - whole) * 100.0);
    std::string hedges;
    switch (hundredths) {
      case 0: break;
      case 1: hedges = "seldom "; break;
      case 5: hedges = "somewhat "; break;
      case 20: hedges = "very "; break;
      case 30: hedges = "extremely "; break;
      case 40: hedges = "very very "; break;
      case 99: hedges = "any "; break;
      default:
        error(at.line, at.column, "rule: " + item + ": a hedge is the index's fraction: .01 seldom, .05 somewhat, "
                                  ".2 very, .3 extremely, .4 very very, .99 any");
        return std::nullopt;
    }
    if (index == 0 && hundredths != 99) return std::string();  // the variable takes no part
    if (index > static_cast<long>(v.terms.size())) {
      error(at.line, at.column, "rule: " + item + ": " + v.name + " has terms 1 to " + std::to_string(v.terms.size()));
      return std::nullopt;
    }
    // `any` is true of every value: the term after it says nothing (FLL writes none).
    const std::string term = index == 0 || hundredths == 99 ? "" : v.terms[static_cast<std::size_t>(index - 1)];
    return v.name + " is " + (*n < 0 ? "not " : "") + hedges + term;
  }

  // "1 2 , 3 (0.5) : 1" -> "if A is a1 and B is b2 then Z is z3 with 0.5".
  void rule(const Value& r, const std::vector<Variable>& inputs, const std::vector<Variable>& outputs) {
    const auto comma = r.text.find(',');
    const auto open = r.text.find('(', comma == std::string::npos ? 0 : comma);
    const auto close = r.text.find(')', open == std::string::npos ? 0 : open);
    const auto colon = r.text.find(':', close == std::string::npos ? 0 : close);
    if (comma == std::string::npos || open == std::string::npos || close == std::string::npos ||
        colon == std::string::npos) {
      error(r.line, r.column, "rule: expected 'inputs , outputs (weight) : connection', e.g. 1 2 , 3 (1) : 1");
      return;
    }
    const auto words = [](const std::string& s) {
      std::istringstream in(s);
      std::vector<std::string> w;
      for (std::string x; in >> x;) w.push_back(x);
      return w;
    };
    const auto in = words(r.text.substr(0, comma)), out = words(r.text.substr(comma + 1, open - comma - 1));
    if (in.size() != inputs.size() || out.size() != outputs.size()) {
      error(r.line, r.column, "rule: expected " + std::to_string(inputs.size()) + " input and " +
                                  std::to_string(outputs.size()) + " output indices, found " +
                                  std::to_string(in.size()) + " and " + std::to_string(out.size()));
      return;
    }
    const Value weight_text{trim(r.text.substr(open + 1, close - open - 1)), r.line, r.column + open + 1};
    const auto weight = number(weight_text, "rule weight");
    const Value connection_text{trim(r.text.substr(colon + 1)), r.line, r.column + colon + 1};
    const auto connection = number(connection_text, "rule connection");
    if (!weight || !connection) return;
    if (*connection != 1.0 && *connection != 2.0) {
      error(connection_text.line, connection_text.column, "rule connection: expected 1 (and) or 2 (or)");
      return;
    }
    std::string antecedent, consequent;
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto p = proposition(in[i], inputs[i], r);
      if (!p) return;
      if (p->empty()) continue;
      antecedent += (antecedent.empty() ? "" : *connection == 1.0 ? " and " : " or ") + *p;
    }
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto p = proposition(out[i], outputs[i], r);
      if (!p) return;
      if (p->empty()) continue;
      consequent += (consequent.empty() ? "" : " and ") + *p;
    }
    if (antecedent.empty() || consequent.empty()) {
      error(r.line, r.column, antecedent.empty()
                                  ? "rule: names no input term (every input index 0): FIS conditions rules on inputs "
                                    "only, so an engine whose rules read an output variable cannot be said in FIS"
                                  : "rule: names no output term (every output index 0)");
      return;
    }
    emit(r.line, "  rule: if " + antecedent + " then " + consequent + (*weight != 1.0 ? " with " + weight_text.text : ""));
  }

  void translate() {
    const Section* system = find("System");
    if (!system) {
      error(0, 0, "no [System] section: this is not a FIS file");
      return;
    }
    for (const auto& s : sections_) {
      const auto numbered = [&](std::string_view kind) {
        return s.name.rfind(kind, 0) == 0 && s.name.size() > kind.size() &&
               s.name.find_first_not_of("0123456789", kind.size()) == std::string::npos;
      };
      const bool known = s.name == "System" || s.name == "Rules" || numbered("Input") || numbered("Output");
      if (!known) error(s.line, 1, "unknown section [" + s.name + "]; expected [System], [InputN], [OutputN] or [Rules]");
    }
    const auto name = quoted(*system, "Name");
    const auto inputs = count(*system, "NumInputs", 10000), outputs = count(*system, "NumOutputs", 10000);
    const std::string conjunction = method(*system, "AndMethod", kTNorms),
                      disjunction = method(*system, "OrMethod", kSNorms),
                      implication = method(*system, "ImpMethod", kTNorms),
                      aggregation = method(*system, "AggMethod", kSNorms),
                      defuzzifier = method(*system, "DefuzzMethod", kDefuzzifiers);
    for (const auto& [key, value] : system->keys) {
      static const std::array kKeys{"Name", "Type", "Version", "NumInputs", "NumOutputs", "NumRules", "AndMethod",
                                    "OrMethod", "ImpMethod", "AggMethod", "DefuzzMethod"};
      if (std::find(kKeys.begin(), kKeys.end(), key) == kKeys.end())
        error(value.line, value.column, "unknown key " + key + " in [System]");
    }
    if (!name || !inputs || !outputs || !problems_.empty()) return;
    emit(system->line, "Engine: " + *name);
    std::vector<Variable> in, out;
    for (long k = 1; k <= *inputs; ++k)
      if (auto v = variable("Input", k, false, aggregation, defuzzifier)) in.push_back(std::move(*v));
    for (long k = 1; k <= *outputs; ++k)
      if (auto v = variable("Output", k, true, aggregation, defuzzifier)) out.push_back(std::move(*v));
    if (!problems_.empty()) return;
    const Section* rules = find("Rules");
    emit(rules ? rules->line : system->line, "RuleBlock: ");
    emit(rules ? rules->line : system->line, "  enabled: true");
    emit(system->line, "  conjunction: " + conjunction);
    emit(system->line, "  disjunction: " + disjunction);
    emit(system->line, "  implication: " + implication);
    emit(system->line, "  activation: General");
    if (rules)
      for (const auto& r : rules->lines) rule(r, in, out);
  }

  std::string_view text_, file_;
  std::vector<Section> sections_;
  std::ostringstream fll_;
  std::vector<std::size_t> origin_;  // per FLL line written, the FIS line it stands for
  Diagnostics problems_;
};

}  // namespace

Result<Engine> read_fis(std::string_view text, std::string_view file_name) { return Reader(text, file_name).run(); }

}  // namespace fuzzygait::fuzzy

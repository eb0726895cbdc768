#include "emit/template_renderer.hpp"

#include <algorithm>
#include <stdexcept>

namespace ocpgen::emit {
namespace {

using Data = kainjow::mustache::data;

struct Tag {
  char kind;  // ' ' variable, '#' section, '^' inverted, '/' end, '!' comment, '>' partial
  std::string key;
  int line;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// The template's tags, following delimiter changes ({{=<% %>=}}).
std::vector<Tag> scan(const std::string& text) {
  std::vector<Tag> tags;
  std::string open = "{{", close = "}}";
  std::size_t pos = 0;
  while (true) {
    const std::size_t b = text.find(open, pos);
    if (b == std::string::npos) break;
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(b), '\n'));
    std::size_t content = b + open.size();
    std::string closing = close;
    if (content < text.size() && text[content] == '{') closing = "}" + close;
    const std::size_t e = text.find(closing, content);
    if (e == std::string::npos) throw std::runtime_error("unclosed tag at line " + std::to_string(line));
    std::string inner = trim(text.substr(content, e - content));
    pos = e + closing.size();
    if (inner.empty()) continue;
    if (inner.front() == '=' && inner.back() == '=') {
      const std::string d = trim(inner.substr(1, inner.size() - 2));
      const auto space = d.find(' ');
      open = d.substr(0, space);
      close = trim(d.substr(space + 1));
      continue;
    }
    char kind = ' ';
    if (std::string("#^/!>&{").find(inner.front()) != std::string::npos) {
      kind = inner.front() == '&' || inner.front() == '{' ? ' ' : inner.front();
      inner = trim(inner.substr(1));
    }
    tags.push_back({kind, inner, line});
  }
  return tags;
}

bool resolves(const std::vector<const Data*>& scopes, const std::string& key) {
  if (key == ".") return true;
  const std::string head = key.substr(0, key.find('.'));
  for (auto it = scopes.rbegin(); it != scopes.rend(); ++it)
    if ((*it)->is_object() && (*it)->get(head)) return true;
  return false;
}

const Data* lookup(const std::vector<const Data*>& scopes, const std::string& key) {
  for (auto it = scopes.rbegin(); it != scopes.rend(); ++it)
    if ((*it)->is_object())
      if (const Data* d = (*it)->get(key)) return d;
  return nullptr;
}

// Checks tags[i..] until the matching section end, once per scope a section opens.
std::size_t check(const std::vector<Tag>& tags, std::size_t i, std::vector<const Data*>& scopes,
                  std::vector<std::string>& missing) {
  while (i < tags.size()) {
    const Tag& t = tags[i];
    if (t.kind == '/') return i;
    if (t.kind == '!' || t.kind == '>') {
      ++i;
      continue;
    }
    if (!resolves(scopes, t.key)) {
      const std::string m = t.key + " (line " + std::to_string(t.line) + ")";
      if (std::find(missing.begin(), missing.end(), m) == missing.end()) missing.push_back(m);
    }
    if (t.kind == ' ') {
      ++i;
      continue;
    }
    const Data* d = lookup(scopes, t.key);
    std::size_t end = i + 1;
    std::vector<const Data*> items;
    if (d && d->is_list() && t.kind == '#') {
      for (const Data& item : d->list_value()) items.push_back(&item);
    } else if (d && d->is_object() && t.kind == '#') {
      items.push_back(d);
    }
    if (items.empty() && d && d->is_list()) {
      // An empty list has no item to resolve its keys in (a model without parameters): the body
      // is skipped, and checked wherever the list has items.
      std::vector<std::string> unresolvable;
      end = check(tags, i + 1, scopes, unresolvable);
    } else if (items.empty()) {
      end = check(tags, i + 1, scopes, missing);  // keys must resolve even where nothing renders
    }
    for (const Data* item : items) {
      scopes.push_back(item);
      end = check(tags, i + 1, scopes, missing);
      scopes.pop_back();
    }
    i = end + 1;
  }
  return i;
}

}  // namespace

std::vector<std::string> missing_keys(const std::string& template_text, const TemplateData& data) {
  std::vector<std::string> missing;
  std::vector<const Data*> scopes = {&data};
  check(scan(template_text), 0, scopes, missing);
  return missing;
}

std::string render_text(const std::string& template_text, const TemplateData& data, const std::string& template_name) {
  const std::vector<std::string> missing = missing_keys(template_text, data);
  if (!missing.empty()) {
    std::string list;
    for (const std::string& m : missing) list += (list.empty() ? "" : ", ") + m;
    throw std::runtime_error("template " + template_name + ": keys not provided: " + list);
  }
  kainjow::mustache::mustache tmpl(template_text);
  if (!tmpl.is_valid()) throw std::runtime_error("template " + template_name + ": " + tmpl.error_message());
  tmpl.set_custom_escape([](const std::string& s) { return s; });
  std::string out = tmpl.render(data);
  if (!tmpl.is_valid()) throw std::runtime_error("template " + template_name + ": " + tmpl.error_message());
  return out;
}

std::string render_template(const std::string& name, const TemplateData& data) {
  const auto& all = embedded_templates();
  const auto it = all.find(name);
  if (it == all.end()) throw std::invalid_argument("no embedded template " + name);
  return render_text(it->second, data, name);
}

}  // namespace ocpgen::emit

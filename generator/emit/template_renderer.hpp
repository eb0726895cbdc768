#pragma once
// Mustache rendering (kainjow) for generated C++: no HTML escaping, and a strict check that every
// key a template uses is provided (kainjow renders a missing key as empty without a word).
// Templates that hold C++ switch delimiters first: `{{=<% %>=}}`, then `<%name%>`, `<%#list%>`.
// Every templates/*.mustache is embedded into the binary at build time, under its file name
// without ".mustache" (e.g. "model.hpp").
#include <kainjow/mustache.hpp>

#include <map>
#include <string>
#include <vector>

namespace ocpgen::emit {

using TemplateData = kainjow::mustache::data;

// name -> template text, for every embedded template.
const std::map<std::string, std::string>& embedded_templates();

// Renders an embedded template. Throws std::invalid_argument for an unknown template and
// std::runtime_error for a template error or a key the data does not provide (naming the key, the
// template and its line).
std::string render_template(const std::string& name, const TemplateData& data);
std::string render_text(const std::string& template_text, const TemplateData& data,
                        const std::string& template_name = "<text>");

// Keys a template refers to that `data` does not provide, as "key (line n)"; empty when complete.
// Mustache scoping: inside a section, keys resolve in each list item first, then outwards.
std::vector<std::string> missing_keys(const std::string& template_text, const TemplateData& data);

}  // namespace ocpgen::emit

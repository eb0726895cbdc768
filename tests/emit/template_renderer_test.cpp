// Template rendering: no HTML escaping, switched delimiters, the strict missing-key check, and
// the embedded templates.
#include <gtest/gtest.h>

#include "emit/template_renderer.hpp"

namespace ocpgen::emit {
namespace {

TEST(Template, RendersCppWithoutHtmlEscaping) {
  TemplateData d;
  d.set("cond", "a && b < c");
  EXPECT_EQ(render_text("{{=<% %>=}}if (<%cond%>) { return; }", d), "if (a && b < c) { return; }");
}

TEST(Template, ListsResolveKeysPerItemThenOutwards) {
  TemplateData item1, item2, list{TemplateData::type::list}, d;
  item1.set("k", "a");
  item2.set("k", "b");
  list.push_back(item1);
  list.push_back(item2);
  d.set("items", list);
  d.set("sep", ";");
  EXPECT_EQ(render_text("{{=<% %>=}}<%#items%><%k%><%sep%><%/items%>", d), "a;b;");
  EXPECT_TRUE(missing_keys("{{=<% %>=}}<%#items%><%k%><%sep%><%/items%>", d).empty());
}

TEST(Template, MissingKeysAreErrorsWithLines) {
  TemplateData d;
  d.set("present", "1");
  const std::string text = "{{=<% %>=}}<%present%>\n<%absent%>\n<%#loop%>x<%/loop%>";
  const std::vector<std::string> missing = missing_keys(text, d);
  ASSERT_EQ(missing.size(), 2u);
  EXPECT_EQ(missing[0], "absent (line 2)");
  EXPECT_EQ(missing[1], "loop (line 3)");
  EXPECT_THROW(render_text(text, d), std::runtime_error);
  // A key missing from one list item only is caught too.
  TemplateData a, b, list{TemplateData::type::list}, d2;
  a.set("k", "1");
  list.push_back(a);
  list.push_back(b);
  d2.set("items", list);
  EXPECT_EQ(missing_keys("{{=<% %>=}}<%#items%><%k%><%/items%>", d2).size(), 1u);
}

TEST(Template, AnEmptyListRendersNothingAndNeedsNoItemKeys) {
  TemplateData d;
  d.set("items", TemplateData{TemplateData::type::list});
  const std::string text = "{{=<% %>=}}[<%#items%><%k%>,<%/items%>]";
  EXPECT_TRUE(missing_keys(text, d).empty());
  EXPECT_EQ(render_text(text, d), "[]");
  // A key that is false still has its section's keys checked.
  TemplateData f;
  f.set("flag", false);
  EXPECT_EQ(missing_keys("{{=<% %>=}}<%#flag%><%k%><%/flag%>", f).size(), 1u);
}

TEST(Template, ModelTemplateIsEmbedded) {
  const auto& all = embedded_templates();
  ASSERT_TRUE(all.count("model.hpp"));
  EXPECT_NE(all.at("model.hpp").find("struct Model"), std::string::npos);
  EXPECT_THROW(render_template("no_such_template.hpp", TemplateData()), std::invalid_argument);
  // Rendering it with no data names its keys.
  try {
    render_template("model.hpp", TemplateData());
    FAIL() << "expected missing keys";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("name (line"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace ocpgen::emit

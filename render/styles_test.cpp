// render/styles.cpp: the table of styles, and the scene's render.style checked against it.
#include <gtest/gtest.h>

#include "author/scene.h"
#include "core/error.h"
#include "render/style.h"

namespace wc {
namespace {

std::string style_error(const Json& render) {
  Scene scene;
  scene.file = "s.json";
  scene.render = render;
  try {
    check_scene_style(scene);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

TEST(Styles, TableHasEachNameOnceAndMakesThem) {
  const auto& t = style_table();
  ASSERT_GE(t.size(), 3u);
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i + 1; j < t.size(); ++j) EXPECT_STRNE(t[i].name, t[j].name);
    EXPECT_TRUE(style_known(t[i].name));
    EXPECT_NE(make_style(t[i].name), nullptr);
  }
  EXPECT_EQ(make_style("photoreal")->kind(), StyleKind::PathTraced);
  EXPECT_EQ(make_style("clay")->kind(), StyleKind::PathTraced);
  EXPECT_EQ(make_style("normals")->kind(), StyleKind::PrimaryHit);
  EXPECT_TRUE(make_style("normals")->display_referred());
  EXPECT_THROW(make_style("oil"), Error);
}

TEST(Styles, TheScenesStyleIsCheckedAgainstTheTable) {
  EXPECT_EQ(style_error(Json::parse(R"({"style": "oil"})")),
            "s.json: render.style: unknown style 'oil' (" + style_names() + ")");
  for (const char* s :
       {"photoreal", "clay", "toon", "normals", "height", "velocity", "wireframe"}) {
    EXPECT_TRUE(style_known(s)) << s;  // every style ../shared/docs/interfaces.md promises
    EXPECT_EQ(style_error(Json{{"style", s}}), "") << s;
  }
  EXPECT_EQ(style_error(Json()), "");              // no render section
  EXPECT_EQ(style_error(Json{{"spp", 4}}), "");    // no style: the default
  EXPECT_NE(style_error(Json{{"style", 3}}), "");  // not a string
}

}  // namespace
}  // namespace wc

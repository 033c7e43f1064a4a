// `contenders` in scenario files: the default list (the methods, in order, named after them), patches
// merged over `control` and read as the base is, and a message naming the JSON path of every bad entry.
#include <gtest/gtest.h>

#include "scenario/contenders.h"
#include "tests/scenario/scenario_errors.h"

namespace polywall {
namespace {

json with_contenders(const json& contenders) {
  json j = diamond_json();
  j["contenders"] = contenders;
  return j;
}

// The four contenders: straight, filtered, filtered and guided, the potential method over MPS.
json four() {
  return json::array(
      {{{"name", "polygon_wall"}},
       {{"name", "pw-safe"}, {"method", "polygon_wall"}, {"control", {{"safety", {{"filter", "barrier"}}}}}},
       {{"name", "pw-guided"},
        {"method", "polygon_wall"},
        {"control", {{"safety", {{"filter", "barrier"}}}, {"guidance", {{"field", "harmonic"}}}}}},
       {{"name", "potential-mps"},
        {"method", "potential"},
        {"control", {{"collision", {{"law", "mps"}, {"solver", "distributed"}}}}}}});
}

TEST(ScenarioContenders, WithoutTheKeyTheyAreTheMethodsInOrder) {
  const Scenario sc = parse_scenario(diamond_json().dump(), "test.json");
  EXPECT_FALSE(sc.named_contenders);
  ASSERT_EQ(sc.contenders.size(), sc.methods().size());
  for (size_t i = 0; i < sc.contenders.size(); ++i) {
    EXPECT_EQ(sc.contenders[i].method, sc.methods()[i]);
    EXPECT_EQ(sc.contenders[i].name, method_name(sc.methods()[i]));
    EXPECT_EQ(sc.contenders[i].hash, sc.hash);  // runs made before contenders are still found
    EXPECT_EQ(sc.contenders[i].control.k_g, sc.control.k_g);
  }
  json one = diamond_json();
  one["methods"].erase("potential");
  const Scenario pw = parse_scenario(one.dump(), "test.json");
  ASSERT_EQ(pw.contenders.size(), 1u);
  EXPECT_EQ(pw.contenders[0].name, "polygon_wall");
}

TEST(ScenarioContenders, PatchesMergeOverTheBaseControl) {
  const Scenario sc = parse_scenario(with_contenders(four()).dump(), "test.json");
  EXPECT_TRUE(sc.named_contenders);
  ASSERT_EQ(sc.contenders.size(), 4u);
  const Contender &plain = sc.contenders[0], &safe = sc.contenders[1], &guided = sc.contenders[2],
                  &mps = sc.contenders[3];
  EXPECT_EQ(plain.name, "polygon_wall");
  EXPECT_EQ(plain.method, Method::polygon_wall);  // the name, as no method is given
  EXPECT_EQ(plain.control.safety.filter, SafetyFilter::none);
  EXPECT_EQ(safe.control.safety.filter, SafetyFilter::barrier);
  EXPECT_EQ(safe.control.guidance.field, Guidance::straight);
  EXPECT_EQ(guided.control.safety.filter, SafetyFilter::barrier);
  EXPECT_EQ(guided.control.guidance.field, Guidance::harmonic);
  EXPECT_EQ(mps.method, Method::potential);
  EXPECT_EQ(mps.control.collision.law, CollisionLaw::mps);
  EXPECT_EQ(mps.control.collision.solver, PressureSolver::distributed);
  // Every key the patch leaves alone is the base's.
  for (const Contender& c : sc.contenders) {
    EXPECT_EQ(c.control.alpha, sc.control.alpha);
    EXPECT_EQ(c.control.x_goal, sc.control.x_goal);
  }
  // The base control stays the file's own.
  EXPECT_EQ(sc.control.safety.filter, SafetyFilter::none);
}

TEST(ScenarioContenders, ObjectsMergeKeyByKeyOtherValuesAreReplacedWhole) {
  const json base = {
      {"alpha", 1}, {"safety", {{"filter", "barrier"}, {"gamma", 0.3}}}, {"collision", "gaussian"}};
  const json merged = merge_control_patch(
      base, {{"safety", {{"gamma", 0.5}}}, {"collision", {{"law", "mps"}}}, {"weights", "binary"}});
  EXPECT_EQ(merged["alpha"], 1);
  EXPECT_EQ(merged["safety"], json({{"filter", "barrier"}, {"gamma", 0.5}}));
  EXPECT_EQ(merged["collision"], json({{"law", "mps"}}));  // a string replaced by an object
  EXPECT_EQ(merged["weights"], "binary");
  EXPECT_EQ(merge_control_patch(base, {{"safety", "none"}})["safety"], "none");  // an object by a string
}

TEST(ScenarioContenders, EachHashIsTheFileItAmountsTo) {
  const json j = with_contenders(four());
  const Scenario sc = parse_scenario(j.dump(), "test.json");
  // The scenario written with contenders[1]'s patch applied and no contenders.
  json alone = diamond_json();
  alone["control"]["safety"] = {{"filter", "barrier"}};
  EXPECT_EQ(sc.contenders[1].hash, parse_scenario(alone.dump(), "t").hash);
  // An unpatched contender amounts to the file without `contenders`.
  EXPECT_EQ(sc.contenders[0].hash, parse_scenario(diamond_json().dump(), "t").hash);
  EXPECT_NE(sc.contenders[1].hash, sc.contenders[2].hash);
  const Scenario view = contender_scenario(sc, sc.contenders[2]);
  EXPECT_EQ(view.control.guidance.field, Guidance::harmonic);
  EXPECT_EQ(view.hash, sc.contenders[2].hash);
  ASSERT_EQ(view.contenders.size(), 1u);
  EXPECT_EQ(view.contenders[0].name, "pw-guided");
  EXPECT_EQ(find_contender(sc, "potential-mps"), &sc.contenders[3]);
  EXPECT_EQ(find_contender(sc, "orca-x"), nullptr);
}

TEST(ScenarioContenders, BadEntriesNameTheirPath) {
  json bad_gamma = four();
  bad_gamma[2]["control"]["safety"]["gamma"] = 2;
  EXPECT_ERROR(with_contenders(bad_gamma), "contenders[2].control.safety.gamma", "(0, 1]");
  json unknown_key = four();
  unknown_key[1]["control"]["safty"] = "none";
  EXPECT_ERROR(with_contenders(unknown_key), "contenders[1].control.safty", "safety");
  json unknown_method = four();
  unknown_method[1]["method"] = "polygon-wall";
  EXPECT_ERROR(with_contenders(unknown_method), "contenders[1].method", "\"polygon-wall\"");
  json not_a_method = json::array({{{"name", "pw-safe"}}});
  EXPECT_ERROR(with_contenders(not_a_method), "contenders[0]", "missing \"method\"");
  json duplicate = four();
  duplicate[3]["name"] = "pw-safe";
  EXPECT_ERROR(with_contenders(duplicate), "contenders[3].name", "contenders[1]");
  for (const char* name : {"", "PW", "pw safe", "../x", "a1234567890123456789012345678901234567890"}) {
    json bad_name = four();
    bad_name[0]["method"] = "polygon_wall";
    bad_name[0]["name"] = name;
    SCOPED_TRACE(name);
    EXPECT_ERROR(with_contenders(bad_name), "contenders[0].name", "expected");
  }
  json no_params = diamond_json();
  no_params["methods"].erase("potential");
  no_params["contenders"] = four();
  EXPECT_ERROR(no_params, "contenders[3].method", "methods.potential");
  json extra = four();
  extra[0]["colour"] = "red";
  EXPECT_ERROR(with_contenders(extra), "contenders[0].colour", "");
  json not_object = four();
  not_object[1]["control"] = "barrier";
  EXPECT_ERROR(with_contenders(not_object), "contenders[1].control", "expected an object");
  EXPECT_ERROR(with_contenders(json::array()), "contenders", "at least one");
  EXPECT_ERROR(with_contenders(json::object()), "contenders", "expected an array");
  // A start the patched filter cannot hold is named under the contender too.
  json margin = four();
  margin[1]["control"]["safety"]["pair_margin"] = 1.5;
  margin[1]["control"]["safety"]["pair_range"] = 2.0;
  margin[1]["control"]["safety"]["max_step"] = 0.1;
  EXPECT_ERROR(with_contenders(margin), "contenders[1].control.safety.pair_margin", "closer than");
}

}  // namespace
}  // namespace polywall

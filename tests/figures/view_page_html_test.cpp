// Tests view.html's text around its data (figures/src/view_page_html.cpp) against the
// rest of the page: the title's two placeholders, the data element view_page's readers look
// for, every element the script looks up present in the HTML, every field the script reads
// present in the data view_page writes for the 120° example (but the one it tests for first),
// and no external resource.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>

#include "fingergait/figures/view_page.h"
#include "support/example_run.h"

namespace fingergait::figures {
namespace {

int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

std::set<std::string> matches(const std::string& text, const std::regex& re) {
  std::set<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator();
       ++it)
    out.insert((*it)[1].str());
  return out;
}

TEST(ViewPageHtml, TheHeadEndsInTheDataElementAndTheTailClosesIt) {
  const std::string head = kViewPageHead, tail = kViewPageTail;
  EXPECT_EQ(head.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count(head, "@TITLE@"), 2);  // <title> and <h1>
  EXPECT_EQ(count(tail, "@TITLE@"), 0);
  const std::string data = "<script type=\"application/json\" id=\"fg-data\">";
  ASSERT_GE(head.size(), data.size());
  EXPECT_EQ(head.substr(head.size() - data.size()), data);
  EXPECT_EQ(tail.rfind("</script>", 0), 0u);
  EXPECT_EQ(tail.substr(tail.size() - 15), "</body></html>\n");
}

TEST(ViewPageHtml, EveryElementTheScriptLooksUpIsInTheHtml) {
  const std::string head = kViewPageHead, tail = kViewPageTail;
  const std::set<std::string> ids = matches(head, std::regex("id=\"([A-Za-z0-9_-]+)\""));
  std::set<std::string> used =
      matches(tail, std::regex("getElementById\\(\"([A-Za-z0-9_-]+)\"\\)"));
  const std::set<std::string> by_el = matches(tail, std::regex("\\bel\\(\"([A-Za-z0-9_-]+)\"\\)"));
  used.insert(by_el.begin(), by_el.end());
  EXPECT_GE(used.size(), 8u);
  for (const std::string& id : used) EXPECT_TRUE(ids.count(id)) << "no element with id " << id;
}

TEST(ViewPageHtml, EveryFieldTheScriptReadsIsInThePagesData) {
  const auto& ex = test_support::example_run();
  const std::string page = view_page(ex.scenario, ex.result.trajectory.rows, {});
  const std::string open = "<script type=\"application/json\" id=\"fg-data\">";
  const std::size_t a = page.find(open) + open.size();
  const nlohmann::json data = nlohmann::json::parse(page.substr(a, page.find("</script>", a) - a));
  const std::set<std::string> read =
      matches(kViewPageTail, std::regex("\\bD\\.([A-Za-z_][A-Za-z0-9_]*)"));
  EXPECT_GE(read.size(), 10u);
  // Fields the script first tests for (`if (D.k)`, `D.k ?`) are optional: the grip force, of
  // a run with a load only (view_page_test reads it from such a run).
  std::set<std::string> optional =
      matches(kViewPageTail, std::regex("if \\(D\\.([A-Za-z0-9_]+)\\)"));
  const std::set<std::string> tested =
      matches(kViewPageTail, std::regex("\\bD\\.([A-Za-z0-9_]+) \\?"));
  optional.insert(tested.begin(), tested.end());
  EXPECT_EQ(optional, std::set<std::string>{"grip"});
  for (const std::string& key : read) {
    if (optional.count(key)) continue;
    EXPECT_TRUE(data.contains(key)) << "the script reads D." << key;
  }
}

TEST(ViewPageHtml, NoExternalResource) {
  const std::string page = std::string(kViewPageHead) + kViewPageTail;
  for (const char* what : {"http:", "https:", "src=", "href=", "url(", "@import", "fetch(",
                           "XMLHttpRequest", "import(", "<link", "<iframe", "<img"})
    EXPECT_EQ(page.find(what), std::string::npos) << what;
}

}  // namespace
}  // namespace fingergait::figures

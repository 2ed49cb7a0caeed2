// The problem list's text: the message first, the path by its tail, fitted to the line.
#include <gtest/gtest.h>

#include <string>

#include "gyropanel/window/editor_panel.hpp"
#include "support/draw_probe.hpp"

namespace gyropanel::window {
namespace {

Diagnostic deep_problem() {
  Diagnostic d;
  d.file = "/home/pilot/a/very/long/directory/name/for/the/problem/list/flight-being-edited.csv";
  d.line = 5;
  d.column = 3;
  d.severity = Severity::Error;
  d.message = "v_hor_kmh must be a number, got \"abc\"";
  return d;
}

TEST(ProblemText, TheMessageComesFirstAndThePathKeepsItsTail) {
  views::testing::ImGuiHarness imgui;
  const Diagnostic d = deep_problem();
  const auto width = [](const std::string& t) { return ImGui::CalcTextSize(t.c_str()).x; };
  // Room for everything: the whole path, after the message.
  const std::string wide = problem_text(d, 4000.0f);
  EXPECT_EQ(wide, "error: v_hor_kmh must be a number, got \"abc\"  (line 5, col 3 of " + d.file + ")");
  // A line with room for the message and the path's last two parts: the path cut from the
  // front to exactly those, so the line ends with the file's name and fits.
  const std::string head = "error: v_hor_kmh must be a number, got \"abc\"  (line 5, col 3 of ";
  const std::string tail = ".../list/flight-being-edited.csv)";
  const float fits = width(head + tail) + 1.0f;
  EXPECT_EQ(problem_text(d, fits), head + tail);
  EXPECT_LE(width(problem_text(d, fits)), fits);
  // No room for the file's name: the place alone.
  EXPECT_EQ(problem_text(d, width(head + "...flight-being-edited.csv)") - 10.0f),
            "error: v_hor_kmh must be a number, got \"abc\"  (line 5, col 3)");
  // A problem of no file is its message.
  Diagnostic plain = d;
  plain.file.clear();
  EXPECT_EQ(problem_text(plain, 300.0f), "error: v_hor_kmh must be a number, got \"abc\"");
}

}  // namespace
}  // namespace gyropanel::window

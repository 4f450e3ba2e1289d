// The progress bar of the long commands (render, animate, evaluate; apps/palpebra/progress_bar.hpp).
#include <gtest/gtest.h>

#include <string>

#include "progress_bar.hpp"

using palpebra::cli::ProgressBar;

// Contract: the progress bar shows the count, the rate and an ETA while running.
TEST(RenderProgress, FormatShowsCountRateAndEta) {
  const std::string s = ProgressBar::format("render", 25, 100, 5.0, 20);
  EXPECT_NE(s.find("25/100"), std::string::npos) << s;
  EXPECT_NE(s.find("5.0/s"), std::string::npos) << s;
  EXPECT_NE(s.find("ETA 0:15"), std::string::npos) << s;
  EXPECT_NE(s.find("[#####...............]"), std::string::npos) << s;
}

// Tests of oasis::plot: PNG size and contents (series and colour-map colours where expected),
// ranges, equal aspect, rows of figures, and the errors on bad input (no file written).
// With OASIS_PLOT_SAMPLE=<path> the SampleFigures test also keeps its picture there.
#include "oasis/plot/figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <string>
#include <vector>

#include "testing/program.h"

namespace oasis::plot {
namespace {

using oasis::testing::FileExists;
using oasis::testing::ScratchFile;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Scratch(const std::string& name) { return ScratchFile("plot_test_", name); }

cv::Mat ColorMask(const cv::Mat& image, Color color) {
  cv::Mat mask;
  const cv::Scalar bgr(color.b, color.g, color.r);
  cv::inRange(image, bgr, bgr, mask);
  return mask;
}

int CountColor(const cv::Mat& image, Color color) {
  return cv::countNonZero(ColorMask(image, color));
}

// The bounding box of the pixels of exactly `color`.
cv::Rect ColorBounds(const cv::Mat& image, Color color) {
  std::vector<cv::Point> points;
  cv::findNonZero(ColorMask(image, color), points);
  return points.empty() ? cv::Rect() : cv::boundingRect(points);
}

void ExpectInvalid(const Figure& figure, const std::string& name, const std::string& message_part) {
  const std::string path = Scratch(name);
  const Status status = figure.WritePng(path);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument) << name << ": " << status.ToString();
  EXPECT_NE(status.message().find(message_part), std::string::npos)
      << name << ": " << status.message();
  EXPECT_FALSE(FileExists(path)) << name;
}

TEST(FigureTest, LinePlotWritesPngOfRequestedSize) {
  Figure figure(640, 480);
  figure.SetTitle("line").SetXLabel("x").SetYLabel("y");
  figure.AddLine("series", {0, 1, 2, 3}, {0, 1, 4, 9}, kBlue);
  const std::string path = Scratch("line.png");
  ASSERT_TRUE(figure.WritePng(path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 640);
  EXPECT_EQ(image.rows, 480);
  EXPECT_GT(CountColor(image, kBlue), 200);
  // Mostly white background.
  EXPECT_GT(CountColor(image, Color{255, 255, 255}), 640 * 480 / 2);
}

TEST(FigureTest, ThickRedLineIsRedAtItsPlace) {
  Figure figure(600, 400);
  figure.SetXRange(0.0, 1.0).SetYRange(0.0, 1.0);
  figure.AddLine("", {-1.0, 2.0}, {0.25, 0.25}, kRed, 6);  // crosses the whole box
  figure.AddLine("", {-1.0, 2.0}, {0.75, 0.75}, kBlue, 6);
  const std::string path = Scratch("red_line.png");
  ASSERT_TRUE(figure.WritePng(path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const cv::Rect red = ColorBounds(image, kRed);
  const cv::Rect blue = ColorBounds(image, kBlue);
  ASSERT_FALSE(red.empty());
  ASSERT_FALSE(blue.empty());
  // Horizontal bands about as thick as the line, across most of the figure.
  EXPECT_GT(red.width, 600 * 0.6);
  EXPECT_GE(red.height, 4);
  EXPECT_LE(red.height, 8);
  EXPECT_GT(CountColor(image, kRed), 0.6 * 600 * 4);
  EXPECT_LT(CountColor(image, kRed), 600 * 8 + 400);
  // y = 0.25 is below y = 0.75, and the two are half the box height apart.
  const double red_row = red.y + red.height / 2.0, blue_row = blue.y + blue.height / 2.0;
  EXPECT_GT(red_row, blue_row + 100);
  EXPECT_LT(red_row, 400);
}

TEST(FigureTest, NonFinitePointBreaksTheLine) {
  Figure figure(600, 400);
  figure.SetXRange(0.0, 3.0).SetYRange(0.0, 1.0);
  figure.AddLine("", {0, 1, kNaN, 2, 3}, {0.5, 0.5, 0.5, 0.5, 0.5}, kRed, 6);
  const std::string path = Scratch("broken_line.png");
  ASSERT_TRUE(figure.WritePng(path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const cv::Rect red = ColorBounds(image, kRed);
  ASSERT_GT(red.width, 300);
  const cv::Mat mask = ColorMask(image, kRed);
  const int gap_from = red.x + static_cast<int>(0.4 * red.width);
  const int gap_to = red.x + static_cast<int>(0.6 * red.width);
  EXPECT_EQ(cv::countNonZero(mask.colRange(gap_from, gap_to)), 0);
  EXPECT_GT(cv::countNonZero(mask.colRange(red.x, gap_from)), 100);
  EXPECT_GT(cv::countNonZero(mask.colRange(gap_to, red.x + red.width)), 100);
}

TEST(FigureTest, GridShowsTheColourMapEnds) {
  EXPECT_EQ(MapColor(0.0).r, 68);
  EXPECT_EQ(MapColor(0.0).g, 1);
  EXPECT_EQ(MapColor(0.0).b, 84);
  EXPECT_EQ(MapColor(1.0).r, 253);
  EXPECT_EQ(MapColor(1.0).g, 231);
  EXPECT_EQ(MapColor(1.0).b, 37);
  EXPECT_EQ(MapColor(-3.0).r, 68);
  EXPECT_EQ(MapColor(kNaN).r, 68);
  EXPECT_EQ(MapColor(7.0).r, 253);

  Grid grid;
  grid.x0 = 0.0;
  grid.y0 = 0.0;
  grid.dx = 1.0;
  grid.dy = 1.0;
  grid.nx = 10;
  grid.ny = 10;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) grid.values.push_back((i + j) / 18.0 * 4.0 - 1.0);
  }
  Figure figure(600, 500);
  figure.SetEqualAspect().AddGrid("value", grid, -1.0, 3.0);
  const std::string path = Scratch("grid.png");
  ASSERT_TRUE(figure.WritePng(path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  // Each end colour fills at least one whole cell (a box of ~400 px gives 40 x 40 px cells).
  EXPECT_GT(CountColor(image, MapColor(0.0)), 400);
  EXPECT_GT(CountColor(image, MapColor(1.0)), 400);
  // Square cells: the lowest-value cell (the largest patch of its colour; the colour bar's end
  // is another) is about square.
  cv::Mat labels, stats, centroids;
  const int count =
      cv::connectedComponentsWithStats(ColorMask(image, MapColor(0.0)), labels, stats, centroids);
  int largest = 1;
  for (int k = 2; k < count; ++k) {
    if (stats.at<int>(k, cv::CC_STAT_AREA) > stats.at<int>(largest, cv::CC_STAT_AREA)) largest = k;
  }
  ASSERT_GT(count, 1);
  const int width = stats.at<int>(largest, cv::CC_STAT_WIDTH);
  const int height = stats.at<int>(largest, cv::CC_STAT_HEIGHT);
  EXPECT_GT(width, 20);
  EXPECT_NEAR(width, height, 2);
}

TEST(FigureTest, EqualAspectMakesUnitsEquallyLong) {
  Figure figure(600, 600);
  figure.SetXRange(0.0, 10.0).SetYRange(0.0, 1.0).SetEqualAspect();
  figure.AddLine("", {0.0, 10.0}, {0.5, 0.5}, kRed, 3);
  figure.AddLine("", {5.0, 5.0}, {0.0, 1.0}, kBlue, 3);
  const std::string path = Scratch("equal.png");
  ASSERT_TRUE(figure.WritePng(path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  const cv::Rect red = ColorBounds(image, kRed);
  const cv::Rect blue = ColorBounds(image, kBlue);
  ASSERT_GT(red.width, 300);
  ASSERT_GT(blue.height, 20);
  EXPECT_NEAR(static_cast<double>(red.width) / blue.height, 10.0, 1.0);
  // The box is centred vertically: the red line (y = 0.5) is near the middle of the image.
  EXPECT_NEAR(red.y + red.height / 2.0, 300.0, 30.0);
}

TEST(FigureTest, DegenerateAndEdgeDataRender) {
  {
    Figure figure(300, 200);
    figure.AddPoints("same", {2.0, 2.0}, {5.0, 5.0}, kGreen);
    EXPECT_TRUE(figure.WritePng(Scratch("same.png")).ok());
  }
  {
    Figure figure(300, 200);
    figure.AddLine("zero", {0.0}, {0.0}, kGreen);
    EXPECT_TRUE(figure.WritePng(Scratch("zero.png")).ok());
  }
  {
    Figure figure(300, 200);
    figure.AddHorizontalLine("threshold", 1.0, kGray);
    EXPECT_TRUE(figure.WritePng(Scratch("threshold.png")).ok());
  }
  {
    Figure figure(300, 200);  // wild values, bad widths, far-away data in a fixed range
    figure.SetXRange(0.0, 1.0).SetYRange(0.0, 1.0);
    figure.AddLine("far", {-1e300, 0.5, 1e300}, {1e300, 0.5, -1e300}, kRed, -4, true);
    figure.AddPoints("far", {1e250, 0.5}, {0.5, -1e250}, kBlue, 0);
    figure.AddSegments("", {{0, 0, 1e200, 1e200}, {kNaN, 0, 1, 1}}, kGreen, 1000);
    EXPECT_TRUE(figure.WritePng(Scratch("far.png")).ok());
  }
  {
    Figure figure(400, 300);
    figure.AddLine("huge", {-1e300, 1e300}, {1e-300, 2e-300}, kRed);
    const Status status = figure.WritePng(Scratch("huge.png"));
    EXPECT_TRUE(status.ok() || status.code() == StatusCode::kInvalidArgument) << status.ToString();
  }
  {
    Figure figure(1, 1);
    figure.SetTitle("tiny").SetXLabel("x").SetYLabel("y").AddLine("a", {0, 1}, {0, 1}, kRed);
    const std::string path = Scratch("tiny.png");
    ASSERT_TRUE(figure.WritePng(path).ok());
    const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
    EXPECT_EQ(image.cols, 1);
    EXPECT_EQ(image.rows, 1);
  }
  {
    Grid grid;  // all values non-finite, constant value range
    grid.nx = 2;
    grid.ny = 1;
    grid.values = {kNaN, kNaN};
    Figure figure(300, 200);
    figure.AddGrid("nothing", grid, 1.0, 1.0);
    EXPECT_TRUE(figure.WritePng(Scratch("nan_grid.png")).ok());
  }
}

TEST(FigureTest, BadInputIsRefusedAndWritesNoFile) {
  ExpectInvalid(Figure(300, 200), "empty.png", "no finite data");
  {
    Figure figure(300, 200);
    figure.AddLine("nan", {kNaN, 1.0}, {0.0, kNaN}, kRed).AddHorizontalLine("h", kNaN, kGray);
    ExpectInvalid(figure, "nan.png", "no finite data");
  }
  {
    Figure figure(300, 200);
    figure.AddLine("proposed", {0, 1, 2}, {0, 1}, kRed);
    ExpectInvalid(figure, "line_sizes.png", "line 'proposed': x has 3 values but y has 2");
  }
  {
    Figure figure(300, 200);
    figure.AddLine("ok", {0, 1}, {0, 1}, kRed).AddPoints("", {0}, {0, 1}, kBlue);
    ExpectInvalid(figure, "points_sizes.png", "points #2");
  }
  Grid grid;
  grid.nx = 3;
  grid.ny = 2;
  grid.values = {1, 2, 3, 4, 5};
  {
    Figure figure(300, 200);
    figure.AddGrid("map", grid, 0.0, 1.0);
    ExpectInvalid(figure, "grid_size.png", "expected nx * ny = 6");
  }
  {
    Grid empty = grid;
    empty.nx = 0;
    empty.values.clear();
    Figure figure(300, 200);
    figure.AddGrid("map", empty, 0.0, 1.0);
    ExpectInvalid(figure, "grid_nx.png", "nx and ny must be positive");
  }
  {
    Grid negative = grid;
    negative.ny = -2;
    Figure figure(300, 200);
    figure.AddGrid("map", negative, 0.0, 1.0);
    ExpectInvalid(figure, "grid_ny.png", "nx and ny must be positive");
  }
  {
    Grid reversed = grid;
    reversed.values.push_back(6);
    Figure figure(300, 200);
    figure.AddGrid("map", reversed, 1.0, 0.0);
    ExpectInvalid(figure, "grid_values.png", "value range");
  }
  {
    Figure figure(300, 200);
    figure.SetXRange(1.0, 1.0).AddLine("", {0, 1}, {0, 1}, kRed);
    ExpectInvalid(figure, "x_range.png", "x range [1, 1] is empty");
  }
  {
    Figure figure(300, 200);
    figure.SetYRange(2.0, 1.0).AddLine("", {0, 1}, {0, 1}, kRed);
    ExpectInvalid(figure, "y_range.png", "y range [2, 1] is empty");
  }
  {
    Figure figure(300, 200);
    figure.SetYRange(0.0, kNaN).AddLine("", {0, 1}, {0, 1}, kRed);
    ExpectInvalid(figure, "nan_range.png", "y range");
  }
  {
    Figure figure(0, 200);
    figure.AddLine("", {0, 1}, {0, 1}, kRed);
    ExpectInvalid(figure, "zero_size.png", "figure size");
  }
}

TEST(FigureTest, UnwritablePathIsAnErrorNamingIt) {
  Figure figure(300, 200);
  figure.AddLine("a", {0, 1}, {0, 1}, kRed);
  const std::string path = Scratch("no_such_directory/figure.png");
  const Status status = figure.WritePng(path);
  EXPECT_EQ(status.code(), StatusCode::kInternal) << status.ToString();
  EXPECT_NE(status.message().find(path), std::string::npos) << status.message();
  EXPECT_FALSE(FileExists(path));
}

TEST(FigureTest, RowIsAsWideAsItsFigures) {
  Figure left(300, 200), right(400, 250);
  left.AddLine("a", {0, 1}, {0, 1}, kRed);
  right.AddPoints("b", {0, 1}, {1, 0}, kBlue);
  const std::string path = Scratch("row.png");
  ASSERT_TRUE(WritePngRow({&left, &right}, path).ok());
  const cv::Mat image = cv::imread(path, cv::IMREAD_COLOR);
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 700);
  EXPECT_EQ(image.rows, 250);
  // The shorter figure is padded with white below.
  const cv::Mat padding = image(cv::Rect(0, 200, 300, 50));
  EXPECT_EQ(cv::countNonZero(ColorMask(padding, Color{255, 255, 255})), 300 * 50);

  Figure bad(300, 200);
  bad.AddLine("bad", {0}, {0, 1}, kRed);
  const std::string bad_path = Scratch("bad_row.png");
  const Status status = WritePngRow({&left, &bad}, bad_path);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(status.message().find("figure 1"), std::string::npos) << status.message();
  EXPECT_FALSE(FileExists(bad_path));
  EXPECT_EQ(WritePngRow({}, bad_path).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(WritePngRow({&left, nullptr}, bad_path).code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(FileExists(bad_path));
}

TEST(FigureTest, SeriesColorsCycle) {
  EXPECT_EQ(SeriesColor(0).r, kBlue.r);
  EXPECT_EQ(SeriesColor(0).g, kBlue.g);
  EXPECT_EQ(SeriesColor(1).r, kOrange.r);
  EXPECT_EQ(SeriesColor(10).g, SeriesColor(0).g);
  EXPECT_EQ(SeriesColor(-1).r, SeriesColor(9).r);
  for (int i = 0; i < 10; ++i) {
    for (int j = i + 1; j < 10; ++j) {
      const Color a = SeriesColor(i), b = SeriesColor(j);
      EXPECT_FALSE(a.r == b.r && a.g == b.g && a.b == b.b) << i << " " << j;
    }
  }
}

TEST(FigureTest, SampleFigures) {
  Figure lines(720, 480);
  lines.SetTitle("predicted uncertainty along the mission")
      .SetXLabel("path length (m)")
      .SetYLabel("U / U_upper");
  std::vector<double> x, proposed, baseline, noisy;
  for (int i = 0; i <= 200; ++i) {
    const double t = i * 2.5;
    x.push_back(t);
    proposed.push_back(0.3 + 0.5 * (1.0 - std::exp(-t / 150.0)) + 0.05 * std::sin(t / 20.0));
    baseline.push_back(0.2 + 0.0024 * t);
    noisy.push_back(i == 120 ? kNaN : 0.9 - 0.001 * t + 0.04 * std::cos(t / 7.0));
  }
  lines.AddLine("proposed", x, proposed, SeriesColor(0));
  lines.AddLine("trackline only", x, baseline, SeriesColor(1), 2, true);
  lines.AddLine("with a gap", x, noisy, SeriesColor(2), 1);
  lines.AddPoints("loop closures", {100, 220, 340, 410}, {0.55, 0.71, 0.8, 0.82}, kRed, 4);
  lines.AddHorizontalLine("threshold", 1.0, kGray);

  Grid grid;
  grid.x0 = -20.0;
  grid.y0 = -10.0;
  grid.dx = 1.0;
  grid.dy = 1.0;
  grid.nx = 40;
  grid.ny = 20;
  for (int j = 0; j < grid.ny; ++j) {
    for (int i = 0; i < grid.nx; ++i) {
      const double px = grid.x0 + i + 0.5, py = grid.y0 + j + 0.5;
      grid.values.push_back(std::exp(-(px * px + py * py) / 80.0) + 0.3 * std::sin(px / 4.0));
    }
  }
  Figure map(560, 480);
  map.SetTitle("saliency map").SetXLabel("x (m)").SetYLabel("y (m)").SetEqualAspect();
  map.AddGrid("saliency", grid, -0.3, 1.3);
  std::vector<Segment> links = {{-15, -5, -5, 5}, {0, -8, 10, 2}, {12, 6, 18, -6}};
  map.AddSegments("links", links, kBlack, 1);
  std::vector<double> track_x, track_y;
  for (int leg = 0; leg < 4; ++leg) {
    const double y = -8.0 + leg * 5.0;
    track_x.push_back(leg % 2 == 0 ? -18.0 : 18.0);
    track_y.push_back(y);
    track_x.push_back(leg % 2 == 0 ? 18.0 : -18.0);
    track_y.push_back(y);
  }
  map.AddLine("trackline", track_x, track_y, kRed, 2);
  map.AddPoints("revisits", {-5, 10}, {5, 2}, kOrange, 5);

  const std::string path = Scratch("sample.png");
  ASSERT_TRUE(WritePngRow({&lines, &map}, path).ok());
  EXPECT_TRUE(FileExists(path));
  if (const char* keep = std::getenv("OASIS_PLOT_SAMPLE"); keep != nullptr && *keep != '\0') {
    const Status kept = WritePngRow({&lines, &map}, keep);
    EXPECT_TRUE(kept.ok()) << kept.ToString();
  }
}

}  // namespace
}  // namespace oasis::plot

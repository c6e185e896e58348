#include "oasis/planning/keyframe_covariance_cache.h"

#include <gtest/gtest.h>

#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// The cache, grown in several calls, must hold the joint covariance of the same keyframes that
// CovarianceRecovery::CrossCovariance gives (full solves Λ⁻¹E, independent of the sparse forward
// substitutions the cache pairs).
TEST(KeyframeCovarianceCacheTest, EqualsTheJointMarginal) {
  auto fixture = testing::MakeSurveyFixture();
  ASSERT_TRUE(fixture->graph.SetFixed(3).ok());
  auto snapshot = fixture->graph.TakeSnapshot();
  ASSERT_TRUE(snapshot.ok());
  auto covariance = CovarianceRecovery::Create(*snapshot);
  ASSERT_TRUE(covariance.ok());
  const int n = (*snapshot)->num_nodes();
  auto cache = KeyframeCovarianceCache::Create(&*covariance, n - 1);
  ASSERT_TRUE(cache.ok()) << cache.status().ToString();
  EXPECT_EQ(cache->num_covered(), 1);

  const std::vector<int> first = {0, 3, 7, 7, 20};  // a repeat, a fixed keyframe
  std::vector<int> second;
  for (int i = 1; i < n - 1; i += 2) second.push_back(i);
  ASSERT_TRUE(cache->Cover(first).ok());
  ASSERT_TRUE(cache->Cover(second).ok());
  ASSERT_TRUE(cache->Cover(first).ok());  // nothing new

  std::vector<int> covered = {n - 1};
  for (int i = 0; i < n - 1; ++i) {
    if (cache->covers(i)) covered.push_back(i);
  }
  EXPECT_EQ(static_cast<int>(covered.size()), cache->num_covered());
  EXPECT_GT(cache->num_covered(), 16);
  std::vector<NodeId> ids;
  for (int i : covered) ids.push_back((*snapshot)->node_id(i));
  auto joint = covariance->CrossCovariance(ids, ids);
  ASSERT_TRUE(joint.ok());
  for (size_t a = 0; a < covered.size(); ++a) {
    for (size_t b = 0; b < covered.size(); ++b) {
      const Matrix6d expected = joint->block<6, 6>(6 * a, 6 * b);
      const Matrix6d actual = cache->Block(covered[a], covered[b]);
      EXPECT_LE((actual - expected).norm(), 1e-9 * joint->norm())
          << "keyframes " << covered[a] << ", " << covered[b];
    }
  }
  EXPECT_TRUE(cache->Block(3, 3).isZero(0.0));
}

TEST(KeyframeCovarianceCacheTest, RefusesIndicesOutsideTheSnapshot) {
  auto fixture = testing::MakeSurveyFixture();
  auto covariance = CovarianceRecovery::Create(fixture->problem.snapshot);
  ASSERT_TRUE(covariance.ok());
  const int n = fixture->problem.snapshot->num_nodes();
  EXPECT_EQ(KeyframeCovarianceCache::Create(&*covariance, n).status().code(),
            StatusCode::kInvalidArgument);
  EXPECT_EQ(KeyframeCovarianceCache::Create(nullptr, 0).status().code(),
            StatusCode::kInvalidArgument);
  auto cache = KeyframeCovarianceCache::Create(&*covariance, 0);
  ASSERT_TRUE(cache.ok());
  const Status refused = cache->Cover({1, -1});
  EXPECT_EQ(refused.code(), StatusCode::kInvalidArgument);
  EXPECT_NE(refused.message().find("-1"), std::string::npos) << refused.ToString();
  EXPECT_FALSE(cache->covers(1));  // nothing half-added
}

}  // namespace
}  // namespace oasis

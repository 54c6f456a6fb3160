// The partition of a suite's work into shards, and `--shard auto`'s reading of the schedulers'
// variables.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>

#include "app/shard_plan.h"

namespace tamarin {
namespace {

// The items shard k runs, from the assignment, as replay selects them.
std::vector<std::size_t> items_of(const std::vector<int>& shard_of, int k) {
    std::vector<std::size_t> items;
    for (std::size_t i = 0; i < shard_of.size(); ++i)
        if (shard_of[i] == k) items.push_back(i);
    return items;
}

TEST(ShardPlan, EveryItemIsInExactlyOneShardForOneToSeventeenShards) {
    for (const std::size_t n : {0u, 1u, 2u, 5u, 16u, 17u, 40u, 97u}) {
        for (int count = 1; count <= 17; ++count) {
            const auto shard_of = partition_work(std::vector<double>(n, 1.0), count);
            ASSERT_EQ(shard_of.size(), n);
            std::vector<int> seen(n, 0);
            for (int k = 0; k < count; ++k)
                for (const std::size_t i : items_of(shard_of, k)) ++seen[i];
            for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen[i], 1) << "item " << i << " of " << n << ", " << count << " shards";
        }
    }
}

TEST(ShardPlan, ByCountTheShardsDifferByAtMostOneItemAndStayInOrder) {
    for (const std::size_t n : {5u, 40u, 97u}) {
        for (int count = 1; count <= 17; ++count) {
            const auto shard_of = partition_work(std::vector<double>(n, 1.0), count);
            EXPECT_TRUE(std::is_sorted(shard_of.begin(), shard_of.end()));
            std::size_t smallest = n, largest = 0;
            for (int k = 0; k < count; ++k) {
                smallest = std::min(smallest, items_of(shard_of, k).size());
                largest = std::max(largest, items_of(shard_of, k).size());
            }
            EXPECT_LE(largest - smallest, 1u) << n << " items, " << count << " shards";
        }
    }
}

// The stated bound: with timings, each shard's cost is within the largest item's cost of the
// mean total/N.
TEST(ShardPlan, WithTimingsEachShardIsWithinTheLargestItemOfTheMean) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> seconds(0.01, 2.0);
    for (int trial = 0; trial < 20; ++trial) {
        std::vector<double> costs(40 + trial * 7);
        for (double& c : costs) c = seconds(random);
        costs[static_cast<std::size_t>(trial)] = 5.0;  // one slow technique
        const double total = std::accumulate(costs.begin(), costs.end(), 0.0);
        const double largest = *std::max_element(costs.begin(), costs.end());
        for (int count = 1; count <= 17; ++count) {
            const auto shard_of = partition_work(costs, count);
            for (int k = 0; k < count; ++k) {
                double cost = 0;
                for (const std::size_t i : items_of(shard_of, k)) cost += costs[i];
                EXPECT_LE(std::abs(cost - total / count), largest + 1e-9)
                    << "trial " << trial << ", shard " << k << " of " << count;
            }
        }
    }
}

TEST(ShardPlan, TimingsMoveTheCutsAwayFromTheExpensiveItems) {
    // Four items, the first as slow as the other three together: by cost it is a shard alone.
    const auto shard_of = partition_work({3.0, 1.0, 1.0, 1.0}, 2);
    EXPECT_EQ(shard_of, (std::vector<int>{0, 1, 1, 1}));
    EXPECT_EQ(partition_work({1.0, 1.0, 1.0, 1.0}, 2), (std::vector<int>{0, 0, 1, 1}));
}

TEST(ShardPlan, ParsesKOfN) {
    auto shard = parse_shard("2/4");
    ASSERT_TRUE(shard);
    EXPECT_EQ(shard->index, 2);
    EXPECT_EQ(shard->count, 4);
    for (const char* bad : {"4/4", "1", "a/b", "-1/3", "1/0", "", "1/2/3"})
        EXPECT_FALSE(parse_shard(bad)) << bad;
}

ShardSpec from(const std::map<std::string, std::string>& variables) {
    auto shard = shard_from_environment([&](const char* name) -> const char* {
        const auto it = variables.find(name);
        return it == variables.end() ? nullptr : it->second.c_str();
    });
    EXPECT_TRUE(shard) << (shard ? "" : shard.error().message);
    return shard ? *shard : ShardSpec{-1, -1, ""};
}

TEST(ShardPlan, AutoReadsSlurmGitLabAndTheGitHubConvention) {
    ShardSpec s = from({{"SLURM_ARRAY_TASK_ID", "3"}, {"SLURM_ARRAY_TASK_COUNT", "4"}});
    EXPECT_EQ(s.index, 3);
    EXPECT_EQ(s.count, 4);
    // --array=1-8: MIN and MAX say where the array starts.
    s = from({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_MAX", "8"},
              {"SLURM_ARRAY_TASK_COUNT", "8"}});
    EXPECT_EQ(s.index, 0);
    EXPECT_EQ(s.count, 8);
    // GitLab's parallel: counts from 1.
    s = from({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "5"}});
    EXPECT_EQ(s.index, 0);
    EXPECT_EQ(s.count, 5);
    s = from({{"TAMARIN_SHARD_INDEX", "2"}, {"TAMARIN_SHARD_COUNT", "3"}});
    EXPECT_EQ(s.index, 2);
    EXPECT_EQ(s.count, 3);
}

TEST(ShardPlan, AutoWithoutAnySchedulerSaysWhatItLookedFor) {
    auto shard = shard_from_environment([](const char*) -> const char* { return nullptr; });
    ASSERT_FALSE(shard);
    EXPECT_NE(shard.error().message.find("SLURM_ARRAY_TASK_ID"), std::string::npos);
    EXPECT_NE(shard.error().message.find("CI_NODE_INDEX"), std::string::npos);
    auto bad = shard_from_environment([](const char* name) -> const char* {
        return std::string(name) == "CI_NODE_INDEX" ? "0" : (std::string(name) == "CI_NODE_TOTAL" ? "2" : nullptr);
    });
    EXPECT_FALSE(bad);  // GitLab never says 0
}

}  // namespace
}  // namespace tamarin

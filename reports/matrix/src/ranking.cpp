#include "quadfault/matrix/detail/ranking.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <map>

#include "quadfault/faults/fault_spec.hpp"
#include "quadfault/reports/metric_columns.hpp"
#include "quadfault/reports/detail/number_format.hpp"

namespace quadfault::matrix {

namespace {

std::string family_of(const Cell& cell) {
  return cell.flown.faults.empty() ? std::string("none") : std::string(faults::type_of(cell.flown.faults.front()));
}

struct Totals {
  double rank_sum = 0.0, value_sum = 0.0;
  int best = 0, valued = 0, variants = 0;
};

/// The ranks of one variant's results (see the header's rule) added to the totals.
void rank_variant(const std::vector<const CellResult*>& group, const reports::MetricColumn& column,
                  std::map<std::string, Totals>& totals, std::map<reports::MetricStatus, int>& uncounted_statuses) {
  std::vector<std::pair<double, const CellResult*>> valued;
  std::vector<const CellResult*> missing;
  for (const CellResult* r : group) {
    const reports::Metric& m = r->metrics.*column.member;
    if (m.ok())
      valued.emplace_back(*m.value(), r);
    else
      missing.push_back(r);
  }
  if (valued.empty()) {
    for (const CellResult* r : missing) ++uncounted_statuses[(r->metrics.*column.member).status()];
    return;
  }
  std::sort(valued.begin(), valued.end(),
            [](const auto& a, const auto& b) { return a.first < b.first || (a.first == b.first && a.second->controller < b.second->controller); });
  for (std::size_t i = 0; i < valued.size();) {
    std::size_t j = i;
    while (j < valued.size() && valued[j].first == valued[i].first) ++j;
    const double shared = 0.5 * static_cast<double>(i + 1 + j);  // mean of ranks i+1 .. j
    for (std::size_t k = i; k < j; ++k) {
      Totals& t = totals[valued[k].second->controller];
      t.rank_sum += shared;
      t.value_sum += valued[k].first;
      ++t.valued;
      ++t.variants;
      if (i == 0) ++t.best;
    }
    i = j;
  }
  const double missing_rank = 0.5 * static_cast<double>(valued.size() + 1 + group.size());
  for (const CellResult* r : missing) {
    Totals& t = totals[r->controller];
    t.rank_sum += missing_rank;
    ++t.variants;
  }
}

Ranking ranking_of(const std::string& key, const std::string& family,
                   const std::vector<std::vector<const CellResult*>>& groups) {
  const reports::MetricColumn& column = reports::metric_column(key);
  std::map<std::string, Totals> totals;
  Ranking ranking{key, family, {}, {}};
  for (const auto& group : groups) rank_variant(group, column, totals, ranking.uncounted_statuses);
  for (const auto& [name, t] : totals)
    ranking.entries.push_back({name, t.rank_sum / t.variants, t.best, t.valued, t.variants,
                               t.valued > 0 ? t.value_sum / t.valued : 0.0});
  std::sort(ranking.entries.begin(), ranking.entries.end(), [](const RankingEntry& a, const RankingEntry& b) {
    return a.mean_rank < b.mean_rank || (a.mean_rank == b.mean_rank && a.controller < b.controller);
  });
  return ranking;
}

}  // namespace

const std::vector<std::string>& ranked_metric_keys() {
  static const std::vector<std::string> keys{"sse_abs_pct", "settling_time_s", "recovery_time_s", "rmse_m", "rmse_mps"};
  return keys;
}

std::vector<Ranking> rank_controllers(const std::vector<Cell>& cells, const std::vector<CellResult>& results) {
  std::map<std::string, std::string> family_of_id;
  for (const Cell& c : cells) family_of_id.emplace(c.id, family_of(c));
  // Variants and families in first-appearance (expansion) order.
  std::vector<std::string> variant_order, families;
  std::map<std::string, std::vector<const CellResult*>> by_variant;
  std::map<std::string, std::string> variant_family;
  for (const CellResult& r : results) {
    auto [it, fresh] = by_variant.try_emplace(r.variant_id);
    if (fresh) {
      variant_order.push_back(r.variant_id);
      const auto f = family_of_id.find(r.id);
      const std::string family = f == family_of_id.end() ? std::string("none") : f->second;
      variant_family.emplace(r.variant_id, family);
      if (std::find(families.begin(), families.end(), family) == families.end()) families.push_back(family);
    }
    it->second.push_back(&r);
  }
  std::vector<Ranking> out;
  for (const std::string& key : ranked_metric_keys()) {
    std::vector<std::vector<const CellResult*>> all;
    for (const auto& v : variant_order) all.push_back(by_variant[v]);
    out.push_back(ranking_of(key, "all", all));
    for (const std::string& family : families) {
      std::vector<std::vector<const CellResult*>> subset;
      for (const auto& v : variant_order)
        if (variant_family[v] == family) subset.push_back(by_variant[v]);
      out.push_back(ranking_of(key, family, subset));
    }
  }
  return out;
}

std::string ranking_markdown(const std::vector<Ranking>& rankings) {
  std::string md =
      "Mean rank over the variants (scenario x sweep point x seed; 1 = best; a flight without the metric ranks "
      "after those with it), with the mean value over the flights that have it in brackets.\n";
  for (std::size_t i = 0; i < rankings.size();) {
    const std::string& key = rankings[i].metric_key;
    std::size_t end = i;
    while (end < rankings.size() && rankings[end].metric_key == key) ++end;
    const reports::MetricColumn& column = reports::metric_column(key);
    reports::Table table;
    table.header = {"controller"};
    for (std::size_t k = i; k < end; ++k) table.header.push_back(rankings[k].family);
    for (const RankingEntry& lead : rankings[i].entries) {  // rows in the order of "all"
      std::vector<std::string> row{lead.controller};
      for (std::size_t k = i; k < end; ++k) {
        const auto& entries = rankings[k].entries;
        const auto e = std::find_if(entries.begin(), entries.end(),
                                    [&](const RankingEntry& x) { return x.controller == lead.controller; });
        if (e == entries.end() || e->variants == 0)
          row.push_back("-");
        else if (e->valued == 0)
          row.push_back(reports::format_fixed(e->mean_rank, 2) + " (none)");
        else
          row.push_back(fmt::format("{} ({})", reports::format_fixed(e->mean_rank, 2),
                                    reports::format_fixed(e->mean_value, column.definition->decimals)));
      }
      table.add_row(std::move(row));
    }
    std::vector<std::string> counts;
    for (const auto& [status, flights] : rankings[i].uncounted_statuses)
      counts.push_back(fmt::format("{} {}", flights, reports::to_string(status)));
    md += fmt::format("\n## {}\n\n", column.definition->title) +
          reports::to_markdown_or(table, counts.empty() ? std::string("No flight.")
                                                        : fmt::format("No flight has a value: {}.", fmt::join(counts, ", ")));
    i = end;
  }
  return md;
}

reports::Table ranking_csv(const std::vector<Ranking>& rankings) {
  reports::Table table;
  table.header = {"metric", "family", "controller", "mean_rank", "best", "valued", "variants", "mean_value"};
  for (const Ranking& r : rankings)
    for (const RankingEntry& e : r.entries)
      table.add_row({r.metric_key, r.family, e.controller, reports::format_fixed(e.mean_rank, 4), std::to_string(e.best),
                     std::to_string(e.valued), std::to_string(e.variants),
                     e.valued > 0 ? reports::format_fixed(e.mean_value, 6) : std::string()});
  return table;
}

}  // namespace quadfault::matrix

#include "quadfault/core/gain_set.hpp"

#include <algorithm>

namespace quadfault::core {

namespace {

template <class F>
struct Each final : GainSet::Visitor {
  explicit Each(F fn) : f(std::move(fn)) {}
  void on(const std::string& name, double& value, const FieldDoc& doc) override { f(name, value, doc); }
  F f;
};
template <class F>
Each(F) -> Each<F>;

}  // namespace

GainSet::GainSet(std::string controller, std::unique_ptr<Concept> self)
    : controller_(std::move(controller)), self_(std::move(self)) {
  auto fields = std::make_shared<std::vector<GainField>>();
  Each collect([&](const std::string& name, double& value, const FieldDoc& doc) {
    for (const auto& f : *fields)
      if (f.name == name) throw std::logic_error("gains of '" + controller_ + "' name '" + name + "' twice");
    fields->push_back({name, doc, value});
  });
  self_->visit(collect);
  fields_ = std::move(fields);
}

GainSet::GainSet(const GainSet& other)
    : controller_(other.controller_), self_(other.self_->clone()), fields_(other.fields_) {}

GainSet& GainSet::operator=(const GainSet& other) {
  if (this != &other) *this = GainSet(other);
  return *this;
}

GainSet::~GainSet() = default;

std::vector<std::string> GainSet::names() const {
  std::vector<std::string> names;
  for (const auto& f : fields()) names.push_back(f.name);
  return names;
}

double& GainSet::at(std::string_view name) const {
  double* found = nullptr;
  Each find([&](const std::string& key, double& value, const FieldDoc&) {
    if (key == name) found = &value;
  });
  self_->visit(find);
  if (found) return *found;
  std::string known;
  for (const auto& f : fields()) known += (known.empty() ? "" : ", ") + f.name;
  throw UnknownGain("controller '" + controller_ + "': unknown gain '" + std::string(name) + "' (known: " + known + ")");
}

double GainSet::get(std::string_view name) const { return at(name); }

void GainSet::set(std::string_view name, double value) { at(name) = value; }

void GainSet::validate() const {
  Each check([&](const std::string& name, double& value, const FieldDoc& doc) {
    require_field(controller_, name, value, doc);
  });
  self_->visit(check);
  try {
    self_->validate_struct();
  } catch (const InvalidParameter& e) {
    const auto& f = fields();
    const bool is_gain = std::any_of(f.begin(), f.end(), [&](const GainField& g) { return g.name == e.field(); });
    if (!is_gain) throw;
    // A rule across fields of the struct, restated against the controller's name.
    throw InvalidParameter(controller_, e.field(), e.value(), e.rule());
  }
}

}  // namespace quadfault::core

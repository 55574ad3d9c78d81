#pragma once
// A controller's gains, type-erased: any gains struct with visit() (fields.hpp: number() and
// vector() fields, each with its FieldDoc) becomes a GainSet that is listed, set by name and
// validated the same way for every controller. The law gets its typed struct back with as<G>().
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeinfo>
#include <vector>

#include "quadfault/core/fields.hpp"
#include "quadfault/core/types.hpp"
#include "quadfault/core/validation.hpp"

namespace quadfault::core {

/// One settable gain: its name (key[i] for an element of a vector field), its documentation and
/// the registered default.
struct GainField {
  std::string name;
  FieldDoc doc;
  double default_value = 0.0;
};

/// Thrown for a gain name the controller does not have; the message lists the known names.
class UnknownGain : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class GainSet {
 public:
  /// Every number of a gains struct with its name, by reference (the visitor GainSet runs).
  struct Visitor {
    virtual ~Visitor() = default;
    virtual void on(const std::string& name, double& value, const FieldDoc& doc) = 0;
    void number(std::string_view key, double& x, Need, const FieldDoc& doc = {}) { on(std::string(key), x, doc); }
    void vector(std::string_view key, Vec3& v, Need, const FieldDoc& doc = {}) {
      for (int i = 0; i < 3; ++i) on(std::string(key) + "[" + std::to_string(i) + "]", v[i], doc);
    }
  };

  /// The gains of `controller` (the name validation errors use); defaults are the registered ones.
  template <class Gains>
  [[nodiscard]] static GainSet of(std::string controller, Gains defaults) {
    static_assert(std::is_copy_constructible_v<Gains>, "a gains struct is a copyable value");
    return GainSet(std::move(controller), std::make_unique<Model<Gains>>(std::move(defaults)));
  }

  GainSet(const GainSet& other);
  GainSet& operator=(const GainSet& other);
  GainSet(GainSet&&) noexcept = default;
  GainSet& operator=(GainSet&&) noexcept = default;
  ~GainSet();

  [[nodiscard]] const std::string& controller() const noexcept { return controller_; }
  /// The settable gains in the struct's visit() order.
  [[nodiscard]] const std::vector<GainField>& fields() const noexcept { return *fields_; }
  [[nodiscard]] std::vector<std::string> names() const;
  /// Throws UnknownGain for a name not in fields().
  [[nodiscard]] double get(std::string_view name) const;
  /// Sets one gain (not validated until validate()); throws UnknownGain for a name not in fields().
  void set(std::string_view name, double value);
  /// Every gain finite and in its range, then the struct's own validate() (rules across fields) if
  /// it has one. Throws InvalidParameter "controller.gain = value: rule".
  void validate() const;

  /// The typed struct; throws std::bad_cast if this set holds another type.
  template <class Gains>
  [[nodiscard]] const Gains& as() const {
    if (self_->type() != typeid(Gains)) throw std::bad_cast();
    return static_cast<const Model<Gains>&>(*self_).gains;
  }

 private:
  struct Concept {
    virtual ~Concept() = default;
    [[nodiscard]] virtual std::unique_ptr<Concept> clone() const = 0;
    virtual void visit(Visitor& v) = 0;
    virtual void validate_struct() const = 0;
    [[nodiscard]] virtual const std::type_info& type() const noexcept = 0;
  };
  template <class Gains>
  struct Model final : Concept {
    explicit Model(Gains g) : gains(std::move(g)) {}
    [[nodiscard]] std::unique_ptr<Concept> clone() const override { return std::make_unique<Model>(gains); }
    void visit(Visitor& v) override { gains.visit(v); }
    void validate_struct() const override {
      if constexpr (requires(const Gains& g) { g.validate(); }) gains.validate();
    }
    [[nodiscard]] const std::type_info& type() const noexcept override { return typeid(Gains); }
    Gains gains;
  };

  GainSet(std::string controller, std::unique_ptr<Concept> self);
  double& at(std::string_view name) const;

  std::string controller_;
  std::unique_ptr<Concept> self_;
  std::shared_ptr<const std::vector<GainField>> fields_;   ///< of the defaults; shared by copies
};

}  // namespace quadfault::core

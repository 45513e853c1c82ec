#pragma once
// Toy representations and modules that exercise the framework in Tests/Framework.

#include <string>

#include "Framework/Module.h"
#include "Representations/Infrastructure/FrameInfo.h"

namespace cuefusion {

/// A produced integer.
struct ToyA {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyA);

/// Derived from ToyA.
struct ToyB {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyB);

/// The cycle counter as seen this cycle.
struct ToyCounter {
  long value = -1;
};
CUEFUSION_REPRESENTATION(ToyCounter);

/// Last cycle's ToyCounter as read through Uses<>.
struct ToyEcho {
  long value = -100;
};
CUEFUSION_REPRESENTATION(ToyEcho);

/// Incremented by its provider: 1 every cycle when reset, growing when persistent.
struct ToyTransient {
  int increments = 0;
};
CUEFUSION_REPRESENTATION(ToyTransient);

/// Same update as ToyTransient but kept across cycles.
struct ToyPersistent {
  int increments = 0;
};
CUEFUSION_PERSISTENT_REPRESENTATION(ToyPersistent);

/// Two representations that form a cycle between CycleFirst and CycleSecond.
struct ToyCycleP {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyCycleP);
struct ToyCycleQ {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyCycleQ);

/// Required by OrphanConsumer, provided by no module.
struct ToyOrphan {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyOrphan);
struct ToyOrphanResult {
  int value = 0;
};
CUEFUSION_REPRESENTATION(ToyOrphanResult);

/// Parameters with every supported kind of field.
struct ToyParameters {
  double gain = 1.5;
  int offset = 3;
  bool enabled = true;
  std::string label = "default";
  std::vector<double> weights{1.0, 2.0};
  struct Limits {
    double low_m = 0.0;
    double high_m = 1.0;
    template <class V>
    void visit(V& v) {
      v("low_m", low_m);
      v("high_m", high_m);
    }
  } limits;
  template <class V>
  void visit(V& v) {
    v("gain", gain);
    v("offset", offset);
    v("enabled", enabled);
    v("label", label);
    v("weights", weights);
    v("limits", limits);
  }
};

/// Provides ToyA = offset + cycle (named so that alphabetical order would run it last).
class ZetaProducer : public Module<ToyParameters> {
 public:
  Requires<FrameInfo> frame{this};
  Provides<ToyA> a{this};
  void update(ToyA& out) { out.value = params.offset + static_cast<int>(frame->cycle); }
};

/// Provides ToyB = 10 * ToyA; must run after ZetaProducer.
class AlphaConsumer : public Module<> {
 public:
  Requires<ToyA> a{this};
  Provides<ToyB> b{this};
  void update(ToyB& out) { out.value = 10 * a->value; }
};

/// Provides ToyCounter = this cycle's number.
class CounterProducer : public Module<> {
 public:
  Requires<FrameInfo> frame{this};
  Provides<ToyCounter> counter{this};
  void update(ToyCounter& out) { out.value = frame->cycle; }
};

/// Reads ToyCounter through Uses<> (last cycle) although it runs after its producer
/// (independent modules run in alphabetical order: CounterProducer first).
class EchoReader : public Module<> {
 public:
  Uses<ToyCounter> previous{this};
  Provides<ToyEcho> echo{this};
  void update(ToyEcho& out) { out.value = previous->value; }
};

/// Increments both a transient and a persistent representation.
class Incrementer : public Module<> {
 public:
  Provides<ToyTransient> transient{this};
  Provides<ToyPersistent> persistent{this};
  void update(ToyTransient& out) { ++out.increments; }
  void update(ToyPersistent& out) { ++out.increments; }
};

/// An alternative provider of ToyA (makes "default" ambiguous for ToyA).
class OtherProducer : public Module<> {
 public:
  Provides<ToyA> a{this};
  void update(ToyA& out) { out.value = -1; }
};

/// CycleFirst needs Q from CycleSecond, which needs P from CycleFirst.
class CycleFirst : public Module<> {
 public:
  Requires<ToyCycleQ> q{this};
  Provides<ToyCycleP> p{this};
  void update(ToyCycleP& out) { out.value = q->value + 1; }
};
class CycleSecond : public Module<> {
 public:
  Requires<ToyCycleP> p{this};
  Provides<ToyCycleQ> q{this};
  void update(ToyCycleQ& out) { out.value = p->value + 1; }
};

/// Requires a representation nobody provides.
class OrphanConsumer : public Module<> {
 public:
  Requires<ToyOrphan> orphan{this};
  Provides<ToyOrphanResult> result{this};
  void update(ToyOrphanResult& out) { out.value = orphan->value; }
};

}  // namespace cuefusion

// SPDX-License-Identifier: GPL-3.0-or-later
// The BT engine's tick rules against a scripted Host that records every
// condition, action and halt call: which children a tick reaches, in what
// order, which actions start fresh, and which running actions get halted.
#include <gtest/gtest.h>

#include <deque>
#include <map>
#include <optional>
#include <string>

#include "interpreter/bt/Engine.h"

namespace btsynth::interp::test {
namespace {

using bt::NodeId;
using bt::NodeKind;
using bt::Status;

// Conditions hold as set in `conds`; an action answers from its script
// (front first), repeating the last answer once the script runs out.
class FakeHost final : public bt::Host {
 public:
  std::map<uint32_t, bool> conds;
  std::map<uint32_t, std::deque<Status>> script;
  std::string log;   // one tick's calls, e.g. "c0 a1* a2 h1" (* fresh, h halted)

  bool condition(uint32_t id) override {
    note("c" + std::to_string(id));
    return conds[id];
  }
  Status action(uint32_t id, bool fresh) override {
    note("a" + std::to_string(id) + (fresh ? "*" : ""));
    auto& s = script[id];
    Status r = s.empty() ? Status::Success : s.front();
    if (s.size() > 1) s.pop_front();
    return r;
  }
  void halt(uint32_t id) override { note("h" + std::to_string(id)); }
  std::string take() {
    std::string l = log;
    log.clear();
    return l;
  }

 private:
  void note(const std::string& s) { log += (log.empty() ? "" : " ") + s; }
};

struct Bt {
  bt::Tree tree;
  NodeId cond(uint32_t i) { return tree.addLeaf(NodeKind::Condition, i, "C" + std::to_string(i)); }
  NodeId act(uint32_t i) { return tree.addLeaf(NodeKind::Action, i, "A" + std::to_string(i)); }
  NodeId leaf(NodeKind k, uint32_t i) { return tree.addLeaf(k, i, "L"); }
  NodeId ctl(NodeKind k, std::vector<NodeId> kids) { return tree.addControl(k, kids); }
  void root(NodeId r) { tree.setRoot(r); }
};

constexpr Status S = Status::Success, F = Status::Failure, R = Status::Running;

// ---- Sequence -----------------------------------------------------------------

// A Sequence resumes at its running child: the condition before it is not
// checked again until the sequence completes.
TEST(EngineSequence, ResumesAtTheRunningChild) {
  Bt b;
  b.root(b.ctl(NodeKind::Sequence, {b.cond(0), b.act(0), b.act(1)}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {R, S};
  h.script[1] = {R, S};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
  h.conds[0] = false;   // not looked at while a0 runs
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0 a1*");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a1");
  // Complete: the next tick starts from the first child again.
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0");
}

TEST(EngineSequence, FailureRewinds) {
  Bt b;
  b.root(b.ctl(NodeKind::Sequence, {b.act(0), b.act(1)}));
  FakeHost h;
  h.script[0] = {S};
  h.script[1] = {R, F, S};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0* a1*");
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "a1");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a0* a1*");
}

// ---- ReactiveSequence ------------------------------------------------------------

// Every tick starts from the first child; when an earlier condition fails,
// the running action is no longer reached and is halted (once), and it
// starts fresh when reached again.
TEST(EngineReactiveSequence, ReticksFromFirstAndHaltsWhenAConditionFails) {
  Bt b;
  b.root(b.ctl(NodeKind::ReactiveSequence, {b.cond(0), b.act(0)}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {R};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0");
  h.conds[0] = false;
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0 h0");
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0");   // halted once only
  h.conds[0] = true;
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
}

// A nested Sequence that a reactive parent stops reaching forgets where it
// was: reached again, it starts from its first child.
TEST(EngineReactiveSequence, NestedSequenceRestartsAfterPreemption) {
  Bt b;
  b.root(b.ctl(NodeKind::ReactiveSequence, {b.cond(0), b.ctl(NodeKind::Sequence, {b.act(0), b.act(1)})}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {S};
  h.script[1] = {R};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0* a1*");
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a1");
  h.conds[0] = false;
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0 h1");
  h.conds[0] = true;
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0* a1*");
}

// ---- SequenceWithMemory -----------------------------------------------------------

// Progress survives a failure: the children that succeeded are skipped.
TEST(EngineSequenceWithMemory, KeepsProgressAcrossFailure) {
  Bt b;
  b.root(b.ctl(NodeKind::SequenceWithMemory, {b.act(0), b.act(1), b.act(2)}));
  FakeHost h;
  h.script[0] = {S};
  h.script[1] = {F, S};
  h.script[2] = {S};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "a0* a1*");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a1* a2*");
  // Complete: it rewinds.
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a0* a1* a2*");
}

// ... and a halt: pre-empted by a reactive parent, it resumes at the child
// that was running (now fresh), not at the first.
TEST(EngineSequenceWithMemory, KeepsProgressAcrossHalt) {
  Bt b;
  b.root(b.ctl(NodeKind::ReactiveSequence,
               {b.cond(0), b.ctl(NodeKind::SequenceWithMemory, {b.act(0), b.act(1), b.act(2)})}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {S};
  h.script[1] = {R};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0* a1*");
  h.conds[0] = false;
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0 h1");
  h.conds[0] = true;
  h.script[1] = {S};
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "c0 a1* a2*");
}

// resetCursors forgets the memory: the next tick starts at the first child.
TEST(EngineSequenceWithMemory, ResetCursorsForgetsProgress) {
  Bt b;
  b.root(b.ctl(NodeKind::SequenceWithMemory, {b.act(0), b.act(1)}));
  FakeHost h;
  h.script[0] = {S};
  h.script[1] = {F};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "a0* a1*");
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "a1*");
  e.resetCursors();
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "a0* a1*");
}

// ---- Fallback ---------------------------------------------------------------------

// A Fallback resumes at its running child without looking at the children
// before it; a failure moves on within the same tick; success rewinds.
TEST(EngineFallback, ResumesAtTheRunningChild) {
  Bt b;
  b.root(b.ctl(NodeKind::Fallback, {b.cond(0), b.act(0), b.act(1)}));
  FakeHost h;
  h.conds[0] = false;
  h.script[0] = {R, F};
  h.script[1] = {R, S};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
  h.conds[0] = true;   // not looked at while a0 runs
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0 a1*");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a1");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "c0");
}

TEST(EngineFallback, AllFailFails) {
  Bt b;
  b.root(b.ctl(NodeKind::Fallback, {b.cond(0), b.act(0)}));
  FakeHost h;
  h.script[0] = {F};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0 a0*");
  EXPECT_EQ(e.tick(), F);
  EXPECT_EQ(h.take(), "c0 a0*");
}

// ---- ReactiveFallback -------------------------------------------------------------

// The goal condition is checked every tick: once it holds, the running
// action is halted.
TEST(EngineReactiveFallback, GoalHoldingHaltsTheAction) {
  Bt b;
  b.root(b.ctl(NodeKind::ReactiveFallback, {b.cond(0), b.act(0)}));
  FakeHost h;
  h.script[0] = {R};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0");
  h.conds[0] = true;
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "c0 h0");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "c0");
}

// A higher-priority branch that starts succeeding... or failing: when the
// first branch fails, the second runs, and the first's running action is
// halted after the tick.
TEST(EngineReactiveFallback, SwitchingBranchesHaltsTheOldAction) {
  Bt b;
  b.root(b.ctl(NodeKind::ReactiveFallback,
               {b.ctl(NodeKind::ReactiveSequence, {b.cond(0), b.act(0)}), b.act(1)}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {R};
  h.script[1] = {R};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0*");
  h.conds[0] = false;
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a1* h0");
  h.conds[0] = true;
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "c0 a0* h1");
}

// ---- OneTime / DisableOneTime -----------------------------------------------------

// Fallback(OneTime, Sequence(A0, DisableOneTime)): A0 runs to success once;
// after that the flag short-cuts it.
TEST(EngineOneTime, RunsTheSubtreeOnce) {
  Bt b;
  NodeId seq = b.ctl(NodeKind::Sequence, {b.act(0), b.leaf(NodeKind::DisableOneTime, 1)});
  b.root(b.ctl(NodeKind::Fallback, {b.leaf(NodeKind::OneTime, 1), seq}));
  FakeHost h;
  h.script[0] = {R, S};
  bt::Engine e(b.tree, h, 2, 0);
  EXPECT_FALSE(e.oneTime(1));
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0*");
  EXPECT_FALSE(e.oneTime(1));
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a0");
  EXPECT_TRUE(e.oneTime(1));
  EXPECT_FALSE(e.oneTime(0));
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "");
  // resetCursors keeps the flags.
  e.resetCursors();
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "");
}

// A sub-tree that fails leaves the flag down, so it is tried again.
TEST(EngineOneTime, FailureLeavesTheFlagDown) {
  Bt b;
  NodeId seq = b.ctl(NodeKind::Sequence, {b.act(0), b.leaf(NodeKind::DisableOneTime, 0)});
  b.root(b.ctl(NodeKind::Fallback, {b.leaf(NodeKind::OneTime, 0), seq}));
  FakeHost h;
  h.script[0] = {F, S};
  bt::Engine e(b.tree, h, 1, 0);
  EXPECT_EQ(e.tick(), F);
  EXPECT_FALSE(e.oneTime(0));
  EXPECT_EQ(e.tick(), S);
  EXPECT_TRUE(e.oneTime(0));
  EXPECT_EQ(h.take(), "a0* a0*");
}

// ---- NotTriggered / Acknowledge ---------------------------------------------------

// ReactiveFallback(NotTriggered, ReactiveSequence(A0, Acknowledge)): nothing
// happens until trigger(); then A0 runs to success and the trigger is
// acknowledged, even if whatever raised it is gone meanwhile.
TEST(EngineReaction, TriggerRunsTheAnswerUntilAcknowledged) {
  Bt b;
  NodeId answer = b.ctl(NodeKind::ReactiveSequence, {b.act(0), b.leaf(NodeKind::Acknowledge, 1)});
  b.root(b.ctl(NodeKind::ReactiveFallback, {b.leaf(NodeKind::NotTriggered, 1), answer}));
  FakeHost h;
  h.script[0] = {R, R, S};
  bt::Engine e(b.tree, h, 0, 2);
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "");
  e.trigger(1);
  EXPECT_TRUE(e.pending(1));
  EXPECT_FALSE(e.pending(0));
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0*");
  EXPECT_EQ(e.tick(), R);
  EXPECT_TRUE(e.pending(1));
  EXPECT_EQ(e.tick(), S);
  EXPECT_FALSE(e.pending(1));
  EXPECT_EQ(h.take(), "a0 a0");
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "");
}

// A trigger raised again while it is pending is still one answer.
TEST(EngineReaction, RepeatedTriggerIsOneAnswer) {
  Bt b;
  NodeId answer = b.ctl(NodeKind::ReactiveSequence, {b.act(0), b.leaf(NodeKind::Acknowledge, 0)});
  b.root(b.ctl(NodeKind::ReactiveFallback, {b.leaf(NodeKind::NotTriggered, 0), answer}));
  FakeHost h;
  h.script[0] = {R, S};
  bt::Engine e(b.tree, h, 0, 1);
  e.trigger(0);
  EXPECT_EQ(e.tick(), R);
  e.trigger(0);
  EXPECT_EQ(e.tick(), S);
  EXPECT_FALSE(e.pending(0));
  EXPECT_EQ(h.take(), "a0* a0");
}

// A reaction guard in front of a mission: while triggered, the mission's
// running action is halted; acknowledged, the mission resumes (fresh).
TEST(EngineReaction, GuardPreemptsTheMission) {
  Bt b;
  NodeId answer = b.ctl(NodeKind::ReactiveSequence, {b.act(0), b.leaf(NodeKind::Acknowledge, 0)});
  NodeId guard = b.ctl(NodeKind::ReactiveFallback, {b.leaf(NodeKind::NotTriggered, 0), answer});
  NodeId mission = b.ctl(NodeKind::SequenceWithMemory, {b.act(1), b.act(2)});
  b.root(b.ctl(NodeKind::ReactiveSequence, {guard, mission}));
  FakeHost h;
  h.script[0] = {R, S};
  h.script[1] = {R};
  bt::Engine e(b.tree, h, 0, 1);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a1*");
  e.trigger(0);
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(h.take(), "a0* h1");
  h.script[1] = {S};
  EXPECT_EQ(e.tick(), S);
  EXPECT_EQ(h.take(), "a0 a1* a2*");
}

// ---- visited() --------------------------------------------------------------------

TEST(EngineVisited, CountsEveryNodeTicked) {
  Bt b;
  b.root(b.ctl(NodeKind::Sequence, {b.cond(0), b.act(0)}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {R, S};
  bt::Engine e(b.tree, h, 0, 0);
  EXPECT_EQ(e.visited(), 0u);
  e.tick();
  EXPECT_EQ(e.visited(), 3u);   // root, c0, a0
  e.tick();
  EXPECT_EQ(e.visited(), 5u);   // root, a0 (resumed)
  Bt r;
  r.root(r.ctl(NodeKind::ReactiveSequence, {r.cond(0), r.cond(1), r.act(0)}));
  FakeHost h2;
  h2.conds[0] = true;
  bt::Engine e2(r.tree, h2, 0, 0);
  e2.tick();
  EXPECT_EQ(e2.visited(), 3u);  // root, c0, c1 (fails)
  h2.conds[1] = true;
  e2.tick();
  EXPECT_EQ(e2.visited(), 7u);
}

}  // namespace
}  // namespace btsynth::interp::test

// ---- Node states and the deciding branch (--trace-nodes, halt reasons) ------

namespace btsynth::interp::test {
namespace {

// A FakeHost that, at each halt, asks the engine which branch decided it.
struct HaltSpy final : bt::Host {
  FakeHost& inner;
  bt::Engine* engine = nullptr;
  std::optional<NodeId> decided;
  explicit HaltSpy(FakeHost& h) : inner(h) {}
  bool condition(uint32_t id) override { return inner.condition(id); }
  Status action(uint32_t id, bool fresh) override { return inner.action(id, fresh); }
  void halt(uint32_t id) override {
    inner.halt(id);
    decided = engine->decidingBranch(*engine->halting());
  }
};

// After a tick every node it reached has the state it returned; the rest
// are idle. A Fallback that a condition now satisfies passes its running
// action by: the engine halts it, and the deciding branch is the condition.
TEST(EngineNodeState, ReachedNodesHoldTheirResultAndTheDeciderIsTheCondition) {
  Bt b;
  const NodeId c0 = b.cond(0), a0 = b.act(0);
  const NodeId fb = b.ctl(NodeKind::ReactiveFallback, {c0, a0});
  const NodeId a1 = b.act(1);
  const NodeId root = b.ctl(NodeKind::ReactiveSequence, {fb, a1});
  b.root(root);
  EXPECT_EQ(b.tree.preorder(), (std::vector<NodeId>{root, fb, c0, a0, a1}));
  FakeHost h;
  h.conds[0] = false;
  h.script[0] = {R};
  h.script[1] = {R};
  HaltSpy spy(h);
  bt::Engine e(b.tree, spy, 0, 0);
  spy.engine = &e;
  EXPECT_EQ(e.tick(), R);
  EXPECT_EQ(e.state(root), bt::NodeState::Running);
  EXPECT_EQ(e.state(c0), bt::NodeState::Failure);
  EXPECT_EQ(e.state(a0), bt::NodeState::Running);
  EXPECT_EQ(e.state(a1), bt::NodeState::Idle);   // not reached
  // The condition now holds: a0 is passed by and halted; a1 starts.
  h.conds[0] = true;
  e.tick();
  EXPECT_EQ(h.take(), "c0 a0* c0 a1* h0");
  ASSERT_TRUE(spy.decided.has_value());
  EXPECT_EQ(*spy.decided, c0);
  EXPECT_EQ(e.lastLeaf(fb), c0);
  EXPECT_EQ(e.state(c0), bt::NodeState::Success);
  EXPECT_EQ(e.state(a0), bt::NodeState::Idle);
  EXPECT_EQ(e.state(a1), bt::NodeState::Running);
}

// In a ReactiveSequence whose first branch now runs an action (a
// reaction's answer), the action of the second branch is halted and the
// deciding branch is the first; its last leaf is the running action.
TEST(EngineNodeState, AnEarlierRunningBranchDecides) {
  Bt b;
  const NodeId a0 = b.act(0);
  const NodeId c0 = b.cond(0);
  const NodeId first = b.ctl(NodeKind::ReactiveFallback, {c0, a0});
  const NodeId a1 = b.act(1);
  b.root(b.ctl(NodeKind::ReactiveSequence, {first, a1}));
  FakeHost h;
  h.conds[0] = true;
  h.script[0] = {R};
  h.script[1] = {R};
  HaltSpy spy(h);
  bt::Engine e(b.tree, spy, 0, 0);
  spy.engine = &e;
  e.tick();   // c0 holds: a1 runs
  h.conds[0] = false;
  e.tick();   // a0 runs first: a1 is halted
  EXPECT_EQ(h.take(), "c0 a1* c0 a0* h1");
  ASSERT_TRUE(spy.decided.has_value());
  EXPECT_EQ(*spy.decided, first);
  EXPECT_EQ(e.lastLeaf(first), a0);
  EXPECT_FALSE(e.halting().has_value());   // only while halting
}

}  // namespace
}  // namespace btsynth::interp::test

// The gizmo tool on a host without GL: an arrow drags along its axis only, a ring turned by a
// typed angle rotates exactly that far about the pivot, a scale square scales by a typed
// factor, Esc puts the points back, and each drag is one undo step.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/GizmoTool.h"

#include <glm/gtc/constants.hpp>

using namespace tool_tests;

namespace {

struct GizmoToolTest : ::testing::Test {
    Host host;
    ui::GizmoTool tool{host};
    const glm::dvec3 corner{2, 2, 0};
    void SetUp() override {
        host.toolDocument().setSelectedPoints({{host.patch(), 1, 1}, {host.patch(), 0, 1}});
    }
    ui::Gizmo gizmo() const { return *tool.gizmo(); }
    // A pixel on a handle: along an arrow, or on a ring, at `fraction` of the way.
    QPointF onArrow(int axis, double fraction = 0.7) const {
        glm::dvec3 p = gizmo().pivot;
        p[axis] += fraction * gizmo().length;
        return host.pixelOf(p);
    }
    QPointF onRing(int axis, double angle) const {
        const int a = (axis + 1) % 3, b = (axis + 2) % 3;
        glm::dvec3 p = gizmo().pivot;
        p[a] += ui::kRingRadius * gizmo().length * std::cos(angle);
        p[b] += ui::kRingRadius * gizmo().length * std::sin(angle);
        return host.pixelOf(p);
    }
};

} // namespace

TEST_F(GizmoToolTest, SitsAtTheSelectionsCentreOrOnItsOnePoint) {
    EXPECT_EQ(gizmo().pivot, glm::dvec3(0, 2, 0)); // (2, 2, 0) and (-2, 2, 0)
    host.toolDocument().setSelectedPoints({{host.patch(), 1, 1}});
    EXPECT_EQ(gizmo().pivot, corner);
    host.toolDocument().setSelectedPoints({});
    EXPECT_FALSE(tool.gizmo());
    EXPECT_FALSE(tool.press(at({200, 150})));
}

TEST_F(GizmoToolTest, AnArrowDragsTheSelectionAlongItsAxisOnly) {
    const QPointF from = onArrow(0);
    ASSERT_TRUE(tool.press(at(from)));
    const QPointF to = from + QPointF(25, 30); // off the arrow: only x follows
    tool.move(at(to, from));
    const glm::dvec3 moved = host.point(1, 1), other = host.point(0, 1);
    EXPECT_GT(moved.x, 2.0);
    EXPECT_EQ(moved.y, 2.0);
    EXPECT_EQ(moved.z, 0.0);
    EXPECT_DOUBLE_EQ(other.x - -2.0, moved.x - 2.0); // both by the same delta
    tool.release(at(to));
    host.toolDocument().undo();
    EXPECT_EQ(host.point(1, 1), corner);
    EXPECT_FALSE(host.toolDocument().canUndo());
}

TEST_F(GizmoToolTest, AnArrowDragTakesATypedDistance) {
    const QPointF from = onArrow(1);
    ASSERT_TRUE(tool.press(at(from)));
    tool.move(at(from + QPointF(0, -20), from));
    EXPECT_TRUE(typeNumber("0.5", [&](QKeyEvent* e) { return tool.key(e); }));
    EXPECT_EQ(host.point(1, 1), glm::dvec3(2, 2.5, 0));
    EXPECT_EQ(host.point(0, 1), glm::dvec3(-2, 2.5, 0));
}

TEST_F(GizmoToolTest, ARingTurnedByATypedAngleRotatesExactlyThatFarAboutThePivot) {
    const QPointF from = onRing(2, 0.3); // the ring about z, seen face on
    ASSERT_TRUE(tool.press(at(from)));
    tool.move(at(onRing(2, 0.6), from));
    EXPECT_TRUE(host.status.contains("Rotating")) << host.status.toStdString();
    EXPECT_TRUE(typeNumber("90", [&](QKeyEvent* e) { return tool.key(e); }));
    // (2, 2) about (0, 2) by 90 degrees counter-clockwise: (0, 4); (-2, 2) goes to (0, 0).
    EXPECT_LT(glm::length(host.point(1, 1) - glm::dvec3(0, 4, 0)), 1e-12);
    EXPECT_LT(glm::length(host.point(0, 1) - glm::dvec3(0, 0, 0)), 1e-12);
    tool.release(at(onRing(2, 0.6)));
    host.toolDocument().undo();
    EXPECT_EQ(host.point(1, 1), corner);
    EXPECT_FALSE(host.toolDocument().canUndo());
}

TEST_F(GizmoToolTest, AScaleSquareScalesByATypedFactorAlongItsAxis) {
    const QPointF from = onArrow(0, ui::kScaleHandleAt);
    ASSERT_TRUE(tool.press(at(from)));
    EXPECT_TRUE(typeNumber("2", [&](QKeyEvent* e) { return tool.key(e); }));
    EXPECT_LT(glm::length(host.point(1, 1) - glm::dvec3(4, 2, 0)), 1e-12);
    EXPECT_LT(glm::length(host.point(0, 1) - glm::dvec3(-4, 2, 0)), 1e-12);
    QKeyEvent enter = key(Qt::Key_Return); // nothing typed: not the tool's
    EXPECT_FALSE(tool.key(&enter));
}

TEST_F(GizmoToolTest, EscPutsTheTurnedPointsBackAndAZeroScaleIsRefused) {
    const QPointF from = onRing(2, 0.3);
    ASSERT_TRUE(tool.press(at(from)));
    tool.move(at(onRing(2, 1.2), from));
    ASSERT_NE(host.point(1, 1), corner);
    QKeyEvent esc = key(Qt::Key_Escape);
    EXPECT_TRUE(tool.key(&esc));
    EXPECT_EQ(host.point(1, 1), corner);
    EXPECT_FALSE(host.toolDocument().canUndo());
    tool.release(at(from));

    ASSERT_TRUE(tool.press(at(onArrow(0, ui::kScaleHandleAt))));
    EXPECT_TRUE(typeNumber("0", [&](QKeyEvent* e) { return tool.key(e); }));
    EXPECT_TRUE(host.status.contains("Not a usable value")) << host.status.toStdString();
    EXPECT_EQ(host.point(1, 1), corner);
}

TEST_F(GizmoToolTest, HoverHighlightsAHandleButLeavesTheMoveToOthers) {
    const int before = host.redraws;
    EXPECT_FALSE(tool.hover(at(onArrow(0))));
    EXPECT_GT(host.redraws, before); // the arrow turns yellow
    ui::ToolOverlay overlay;
    tool.drawOverlay(overlay);
    EXPECT_FALSE(overlay.handles.empty());
    const bool yellow = std::any_of(overlay.handles.begin(), overlay.handles.end(), [](const ui::ColoredVertex& v) {
        return v.r > 0.9f && v.g > 0.8f && v.b < 0.5f;
    });
    EXPECT_TRUE(yellow);
}

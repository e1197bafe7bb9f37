// The hole tool on a host without GL: a round hole from its centre out, a rectangle corner to
// corner, in the (u, v) under the cursor (on the square, u and v are linear in x and y); one
// undo step; one hole per use; Esc and a press off the patch cut nothing.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/HoleTool.h"

#include "patchwork/core/Trim.h"

using namespace tool_tests;

namespace {
const core::PatchObject& square(Host& host) { return *host.toolDocument().patch(host.patch()); }
} // namespace

TEST(HoleTool, ARoundHoleIsCutFromItsCentreOutAsOneStep) {
    Host host;
    ui::HoleTool tool(host, ui::HoleTool::Shape::Round);
    const glm::dvec3 centre{0.4, -0.2, 0}, rim{1.0, 0.6, 0};
    const QPointF from = host.pixelOf(centre), to = host.pixelOf(rim);
    ASSERT_TRUE(tool.press(at(from)));
    tool.move(at(to, from));
    ASSERT_EQ(tool.preview().size(), 1u); // drawn while dragging
    tool.release(at(to));
    EXPECT_TRUE(tool.finished());
    const auto& trims = square(host).trims;
    ASSERT_EQ(trims.size(), 1u);
    EXPECT_EQ(trims[0].kind, core::TrimLoop::Kind::Hole);
    const glm::dvec2 c = uvOnSquare(centre);
    const double radius = glm::length(uvOnSquare(rim) - c);
    // Every point of the loop at that radius from that centre (u, v).
    for (const auto& curve : trims[0].curves)
        for (int k = 0; k <= 16; ++k) {
            const auto [t0, t1] = curve.domain();
            const double t = t0 + (t1 - t0) * k / 16;
            EXPECT_NEAR(glm::length(curve.evaluate(t) - c), radius, 1e-6);
        }
    host.toolDocument().undo();
    EXPECT_TRUE(square(host).trims.empty());
}

TEST(HoleTool, ARectangleRunsFromCornerToCorner) {
    Host host;
    ui::HoleTool tool(host, ui::HoleTool::Shape::Rectangle);
    const glm::dvec3 a{-1, -1, 0}, b{0.5, 1.5, 0};
    tool.press(at(host.pixelOf(b)));
    tool.release(at(host.pixelOf(a)));
    const auto& trims = square(host).trims;
    ASSERT_EQ(trims.size(), 1u);
    core::Bounds box;
    for (const auto& curve : trims[0].curves)
        for (int k = 0; k <= 8; ++k) {
            const auto [t0, t1] = curve.domain();
            const double t = t0 + (t1 - t0) * k / 8;
            const glm::dvec2 p = curve.evaluate(t);
            box.add({p.x, p.y, 0});
        }
    const glm::dvec2 lo = uvOnSquare(a), hi = uvOnSquare(b);
    EXPECT_NEAR(box.lo.x, lo.x, 1e-9);
    EXPECT_NEAR(box.lo.y, lo.y, 1e-9);
    EXPECT_NEAR(box.hi.x, hi.x, 1e-9);
    EXPECT_NEAR(box.hi.y, hi.y, 1e-9);
}

TEST(HoleTool, EscAndAPressOffThePatchCutNothing) {
    Host host;
    ui::HoleTool tool(host, ui::HoleTool::Shape::Round);
    EXPECT_TRUE(tool.press(at({2, 2}))); // off the patch: the left button is still the tool's
    EXPECT_TRUE(host.status.contains("Press on a patch"));
    tool.release(at({30, 30}));
    EXPECT_FALSE(tool.finished()); // still waiting for a press on a patch
    tool.press(at(host.pixelOf({0, 0, 0})));
    QKeyEvent esc = key(Qt::Key_Escape);
    EXPECT_TRUE(tool.key(&esc));
    EXPECT_TRUE(tool.finished());
    tool.release(at(host.pixelOf({1, 1, 0})));
    EXPECT_TRUE(square(host).trims.empty());
    EXPECT_FALSE(host.toolDocument().canUndo());
}

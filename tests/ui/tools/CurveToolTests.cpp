// Curve by points on a host without GL: clicks land on the view's construction plane where the
// rays through them meet it, Enter makes one curve (one undo step) of the right degree, grid
// snapping rounds the clicks, Backspace takes one back, Esc makes nothing.
#include "ToolTestHost.h"

#include "patchwork/ui/tools/CurveTool.h"
#include "patchwork/ui/views/Overlays.h"

using namespace tool_tests;

TEST(CurveTool, ClicksLandOnTheFrontViewsXZPlaneAndEnterMakesTheCurve) {
    Host host(editor::StandardView::Front);
    ui::CurveTool tool(host);
    EXPECT_EQ(host.cursor, Qt::CrossCursor);
    EXPECT_TRUE(host.status.contains("XZ"));
    const std::vector<QPointF> clicks{{100, 200}, {180, 90}, {260, 120}};
    for (const QPointF& c : clicks) {
        ASSERT_TRUE(tool.press(at(c)));
        tool.release(at(c));
    }
    ASSERT_EQ(tool.points().size(), 3u);
    for (size_t k = 0; k < clicks.size(); ++k) {
        const glm::dvec3 expected = host.onPlane(clicks[k], 1);
        EXPECT_EQ(tool.points()[k].y, 0.0); // exactly on the plane
        EXPECT_LT(glm::length(tool.points()[k] - expected), 1e-12);
    }
    QKeyEvent enter = key(Qt::Key_Return);
    EXPECT_TRUE(tool.key(&enter));
    EXPECT_TRUE(tool.finished());
    const auto& curves = host.toolDocument().scene().curves;
    ASSERT_EQ(curves.size(), 1u);
    EXPECT_EQ(curves[0].curve.degree(), 2); // three points: a quadratic
    EXPECT_EQ(curves[0].curve.points(), tool.points());
    host.toolDocument().undo();
    EXPECT_TRUE(host.toolDocument().scene().curves.empty());
}

TEST(CurveTool, GridSnappingRoundsTheClicksAndBackspaceTakesOneBack) {
    Host host; // perspective: the XY plane
    host.gridSnap = true;
    ui::CurveTool tool(host);
    const double step = ui::sceneGridStep(host.toolDocument().scene().bounds());
    for (const QPointF& c : {QPointF(120, 100), QPointF(250, 200), QPointF(300, 60)})
        tool.press(at(c));
    QKeyEvent back = key(Qt::Key_Backspace);
    EXPECT_TRUE(tool.key(&back));
    ASSERT_EQ(tool.points().size(), 2u);
    for (const glm::dvec3& p : tool.points()) {
        EXPECT_EQ(p.z, 0.0);
        for (double c : {p.x, p.y})
            EXPECT_NEAR(c / step, std::round(c / step), 1e-9);
    }
    EXPECT_LT(glm::length(tool.points()[1] - host.onPlane({250, 200})), step); // the nearest grid point
    const auto curve = tool.preview();
    ASSERT_TRUE(curve);
    EXPECT_EQ(curve->degree(), 1);
}

TEST(CurveTool, EscMakesNothingAndAlongThePlaneNoPointLands) {
    Host host;
    ui::CurveTool tool(host);
    tool.press(at({100, 100}));
    QKeyEvent esc = key(Qt::Key_Escape);
    EXPECT_TRUE(tool.key(&esc));
    EXPECT_TRUE(tool.finished());
    EXPECT_TRUE(host.toolDocument().scene().curves.empty());
    EXPECT_FALSE(host.toolDocument().canUndo());

    host.setCamera(core::Camera{{0, -10, 0}, {0, 0, 0}, {0, 0, 1}, 40}); // looking along z = 0
    EXPECT_FALSE(ui::onConstructionPlane(host, {200, 150}));
}

TEST(CurveTool, OnePointMakesNoCurve) {
    Host host;
    ui::CurveTool tool(host);
    tool.press(at({150, 150}));
    QKeyEvent enter = key(Qt::Key_Return);
    tool.key(&enter);
    EXPECT_TRUE(host.toolDocument().scene().curves.empty());
    EXPECT_TRUE(host.status.contains("two points"));
}

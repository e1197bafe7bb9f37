#pragma once
// Every edit of the document, in one service: each checks its input against the model,
// becomes exactly one undo step when it is done, and otherwise changes nothing and returns
// the refusal (also announced through Document::editRefused for the status bar). Widgets
// call only this to change the scene; they read the Document.
#include "patchwork/core/Error.h"
#include "patchwork/editor/Document.h"

#include "patchwork/core/Continuity.h"

#include <QObject>

#include <functional>

#include <glm/mat4x4.hpp>

namespace editor {

enum class KnotPreset { ClampedUniform, Uniform };

class Editor : public QObject {
    Q_OBJECT
public:
    explicit Editor(Document* document, QObject* parent = nullptr);
    Document* document() const { return m_document; }

    // --- control points and weights
    // Moves `points` from `from` to `to`. Moves with one dragId >= 0 merge into one step.
    core::Status moveControlPoints(const std::vector<ControlPointRef>& points,
                                   const std::vector<glm::dvec3>& from,
                                   const std::vector<glm::dvec3>& to, int dragId = -1);
    // Takes back the step of drag `dragId` if it is the latest one (Esc during a drag).
    void cancelDrag(int dragId);
    core::Status setControlPoint(const ControlPointRef& point, const glm::dvec3& position);
    core::Status setWeight(const ControlPointRef& point, double weight);

    // --- knots and degrees
    core::Status setKnot(core::ObjectId patch, core::ParamDir dir, int index, double value);
    core::Status insertKnot(core::ObjectId patch, core::ParamDir dir, double value);
    core::Status applyKnotPreset(core::ObjectId patch, core::ParamDir dir, KnotPreset preset);
    core::Status raiseDegree(core::ObjectId patch, core::ParamDir dir); // exact
    // Not exact: new degrees with clamped uniform knots on the same net.
    core::Status setDegrees(core::ObjectId patch, int du, int dv);

    // --- trim loops, in the patch's (u, v): control-point drags and exact edits keep them
    // where they are on the surface. Each refused when a loop is malformed, leaves the domain
    // or crosses another (the region rule is then undefined there).
    core::Status setTrimLoops(core::ObjectId patch, std::vector<core::TrimLoop> loops,
                              const QString& text);
    core::Status removeTrimLoop(core::ObjectId patch, int loop);
    core::Status addCircularHole(core::ObjectId patch, glm::dvec2 centre, double radius);
    core::Status addRectangularHole(core::ObjectId patch, glm::dvec2 corner, glm::dvec2 opposite);

    // --- patches
    core::Result<core::ObjectId> addPatch(const core::BSplineSurface& surface,
                                          const QString& name);
    core::Result<core::ObjectId> duplicatePatch(core::ObjectId patch);
    // Adds the patches and meshes of another scene (File > Import; a CAD file's mesh fallbacks
    // too: nothing read is dropped) as one step; refused when there are none.
    core::Status importObjects(std::vector<core::PatchObject> patches,
                               std::vector<core::MeshObject> meshes, const QString& source);
    core::Status removePatch(core::ObjectId patch);
    // The picture size saved with the scene (none: the active view's), one undo step; refused
    // outside 1 .. render::kMaxImageSide a side.
    core::Status setRenderSize(std::optional<core::ImageSize> size);
    core::Status renamePatch(core::ObjectId patch, const QString& name);
    core::Status setMaterial(core::ObjectId patch, const core::Material& material,
                             const QString& what);

    // --- transforms (maps from modeling/Transform.h; exact: B-splines are affinely invariant)
    core::Status transformPoints(const std::vector<ControlPointRef>& points, const glm::dmat4& m,
                                 const QString& text);
    // Whole patches, or transformed copies of them (`copy`: duplicate with transform), as one
    // step. A reflection also reverses u, so normals keep pointing the way they did. Returns the
    // patches changed or added.
    core::Result<std::vector<core::ObjectId>> transformPatches(
        const std::vector<core::ObjectId>& patches, const glm::dmat4& m, bool copy,
        const QString& text);

    // --- patch operations (modeling/PatchOperations.h), one step each
    // The upper part becomes a new patch after the original (same material, name + " 2").
    core::Result<core::ObjectId> splitPatch(core::ObjectId patch, core::ParamDir dir, double t);
    // b joins a along the edges that meet (b reoriented as needed); b is removed.
    core::Status joinPatches(core::ObjectId a, core::ObjectId b);
    core::Status reversePatch(core::ObjectId patch, core::ParamDir dir);
    core::Status swapPatchDirections(core::ObjectId patch);
    core::Status refinePatch(core::ObjectId patch, int divisionsU, int divisionsV);
    // Replaces the surface by its least-squares rebuild; returns the deviation it was told.
    core::Result<double> rebuildPatch(core::ObjectId patch, int degreeU, int degreeV, int countU,
                                      int countV);

    // Moves `patch`'s edge onto `target`'s at G0, G1 or G2 (modeling/MatchEdge.h); returns the
    // continuity reached, as measured afterwards.
    core::Result<core::EdgeContinuity> matchEdge(core::ObjectId patch, int edge,
                                                 core::ObjectId target, int targetEdge, int level);

    // --- curves in space (s3d N blocks): the surface tools' input
    core::Result<core::ObjectId> addCurve(const core::NurbsCurve& curve, const QString& name);
    core::Status removeCurve(core::ObjectId curve);
    core::Status insertCurveKnot(core::ObjectId curve, double t); // exact
    core::Status raiseCurveDegree(core::ObjectId curve);          // exact
    core::Status setCurveWeight(core::ObjectId curve, int index, double weight);
    core::Status setCurveKnot(core::ObjectId curve, int index, double value);

    // A new patch from curves (in the order given): extrude and revolve take one, ruled two,
    // loft two or more, Coons four (bottom, top, left, right), sweep two (profile, rail; not
    // exact: lastDeviation() then says how far it strays from the ideal sweep).
    enum class SurfaceTool { Extrude, Revolve, Ruled, Loft, Coons, Sweep };
    struct SurfaceToolParameters {
        glm::dvec3 vector{0, 0, 1};                   // extrude
        glm::dvec3 axisPoint{0.0}, axis{0, 0, 1};     // revolve
        double degrees = 360;                         // revolve
        int sections = 0;                             // sweep (0: its default)
    };
    core::Result<core::ObjectId> addSurfaceFromCurves(SurfaceTool tool,
                                                      const std::vector<core::ObjectId>& curves,
                                                      const SurfaceToolParameters& parameters);
    double lastDeviation() const { return m_lastDeviation; }

    // --- history
    void undo();
    void redo();

private:
    core::Result<const core::PatchObject*> requirePatch(core::ObjectId patch,
                                                        const QString& purpose) const;
    core::Status refuse(const QString& reason, const std::string& field = {}) const;
    core::Status replaceSurface(core::ObjectId patch, core::BSplineSurface surface,
                                const QString& text);
    // What is wrong with `loops` on `surface`'s domain, or an empty string.
    static QString trimProblem(const std::vector<core::TrimLoop>& loops,
                               const core::BSplineSurface& surface);

    // `describe` turns the curve's name into the undo step's text.
    core::Status replaceCurve(core::ObjectId curve,
                              const std::function<core::NurbsCurve(const core::NurbsCurve&)>& edit,
                              const std::function<QString(const QString& name)>& describe);

    Document* m_document;
    double m_lastDeviation = 0;
};

} // namespace editor

// crustmesh: Delaunay triangulation, Voronoi diagrams, reconstruction and meshing, from Rust via
// WebAssembly. `await init()` once, then every call is synchronous.

export { init, type InitInput } from './init.js';
export { init as default } from './init.js';
export { triangulate, Delaunator, type Triangulation } from './triangulate.js';
export { Delaunay } from './delaunay.js';
export { Voronoi, type Bounds, type CellPolygon } from './voronoi.js';
export { orient2d, incircle, dotSign, circumcircle } from './predicates.js';
export { Path, Polygon, type PathContext } from './path.js';
export { type Coords } from './coords.js';
export { Scene, palette, rgba, fade, colormap, type ColormapName, type Color, type Style, type HighlightState, type Rect, type ViewTransform, type Palette } from './render.js';
export { View3d, type Camera3d, type SurfaceStyle, type TetStyle } from './view3d.js';
export {
  crust, nnCrust, medialAxis, lfs, epsilonSample, samplingEpsilon, parametricCurve, freehandCurve, FeatureSize,
  type Curve, type Curves, type CrustResult, type CrustOptions, type CrustStages, type MedialAxis, type Sample, type SampleOptions, type ShapeSpec,
} from './reconstruct.js';
export {
  refine, constrained, conforming, triangulatePolygon, Refiner,
  type Pslg, type Mesh2D, type MeshStats, type RefineOptions, type RefineEvent, type UnfixedReason,
} from './mesh.js';
export {
  lloyd, odt, optimize, quality, cvtCells,
  type SmoothOptions, type SmoothHistory, type SmoothedMesh, type OptimizeOptions, type OptimizePhases, type Quality, type Spread, type CvtCells, type MeshInput,
} from './optimize.js';
export {
  solvePoisson,
  type PoissonProblem, type PoissonSolution, type SolveOptions as PoissonOptions, type Preconditioner, type Field,
} from './fem.js';
export {
  structuredMesh, advancingFront, quadtreeCells,
  type StructuredKind, type StructuredOptions, type AdvancingFront, type FrontApex,
} from './structured.js';
export {
  delaunay3d, poles, crust3d, cocone, surfaceSamples, readSurface, writeSurface,
  type Surface, type TetMesh, type Delaunay3d, type Poles, type SurfaceReport, type Reconstruction3d, type Reconstruction3dStages,
  type Crust3dOptions, type CoconeOptions, type SurfaceShape, type SurfaceReadFormat, type SurfaceWriteFormat,
} from './space.js';
export {
  readTriangle, writeTriangle, writeTetMesh,
  type TriangleFile, type TriangleReadFormat, type TriangleWriteFormat, type TetMeshWriteFormat,
} from './triangle-files.js';
export {
  mesh3d, FEATURE_KINDS,
  type FeatureKind, type Mesh3dOptions, type Mesh3dProgress, type Mesh3dResult, type Mesh3dReport, type Mesh3dStage, type TetQuality,
} from './mesh3d.js';
export {
  polyhedron, sharpEdges, dihedralAngles, minDihedrals, radiusEdgeRatios, tetQuality, circumcenters3d,
  type Polyhedron, type PolyhedronKind, type PolyhedronParams,
} from './polyhedra.js';
export { triangleAngles, minAngles } from './measures.js';

// The lessons in the course's order (docs/CURRICULUM.md). A new lesson is a module in
// this folder and one entry here.

import type { Chapter, Lesson } from '../lesson.js';
import { contextLesson } from './context.js';
import { pointsToShape } from './points-to-shape.js';
import { medialAxisLesson } from './medial-axis.js';
import { lfsLesson } from './lfs.js';
import { epsilonSamplesLesson } from './epsilon-samples.js';
import { lemmaLesson } from './lemma.js';
import { delaunayNeighboursLesson } from './delaunay-neighbours.js';
import { oneSampleLesson } from './one-sample.js';
import { crustLesson } from './crust.js';
import { nnCrustLesson } from './nn-crust.js';
import { sliversLesson } from './slivers.js';
import { polesLesson, medialAxis3dLesson } from './poles.js';
import { crust3dLesson, coconeLesson, bunnyLesson } from './crust3d.js';
import { whyMeshesLesson } from './why-meshes.js';
import { galleryLesson } from './gallery.js';
import { structuredLesson } from './structured.js';
import { pslgEditorLesson } from './pslg-editor.js';
import { encroachmentLesson } from './encroachment.js';
import { ruppertStepsLesson } from './ruppert-steps.js';
import { doublingAngleLesson } from './doubling-angle.js';
import { pslgLfsLesson } from './pslg-lfs.js';
import { ruppertConstantsLesson } from './ruppert-constants.js';
import { sizeOptimalityLesson } from './size-optimality.js';
import { smallAnglesLesson } from './small-angles.js';
import { offCentersLesson } from './off-centers.js';
import { lloydLesson } from './lloyd.js';
import { smoothingCompareLesson } from './smoothing-compare.js';
import { refineSmoothLesson } from './refine-smooth.js';
import { poissonLesson } from './poisson.js';
import { boundaryRecoveryLesson, refinement3dLesson, sliverRemovalLesson } from './mesh3d.js';

export const chapters: { id: Chapter; title: string; intro: string }[] = [
  {
    id: 'reconstruction',
    title: 'Reconstruction',
    intro: 'From points to shape: recovering a curve or a surface from the points a sensor measured on it.',
  },
  {
    id: 'meshing',
    title: 'Meshing',
    intro: 'From shape to good triangles: cutting a domain into elements of controlled shape and size, as few as possible.',
  },
];

export const lessons: Lesson[] = [
  contextLesson,
  pointsToShape,
  medialAxisLesson,
  lfsLesson,
  epsilonSamplesLesson,
  lemmaLesson,
  delaunayNeighboursLesson,
  oneSampleLesson,
  crustLesson,
  nnCrustLesson,
  sliversLesson,
  polesLesson,
  medialAxis3dLesson,
  crust3dLesson,
  coconeLesson,
  bunnyLesson,
  whyMeshesLesson,
  galleryLesson,
  structuredLesson,
  pslgEditorLesson,
  encroachmentLesson,
  ruppertStepsLesson,
  doublingAngleLesson,
  pslgLfsLesson,
  ruppertConstantsLesson,
  sizeOptimalityLesson,
  smallAnglesLesson,
  offCentersLesson,
  lloydLesson,
  smoothingCompareLesson,
  refineSmoothLesson,
  boundaryRecoveryLesson,
  refinement3dLesson,
  sliverRemovalLesson,
  poissonLesson,
];

// Cantilevered deck with a hatch cut-out, for tmdfe's Gmsh import (mesh/gmsh_reader.h).
// SI units (m). x along the cantilever, root (wall) at x = 0, tip at x = 6; y across,
// -1.5 .. 1.5; z up. Deck in the plane z = 0, meshed with quadrangles whose normals point
// +z (the outer curve loop runs counter-clockwise seen from +z).
// Regenerate platform.msh with scripts/mesh-cases.sh (Gmsh 4.8, Debian package gmsh).

Mesh.MshFileVersion = 4.1;  // the only version tmdfe reads
Mesh.Binary = 0;            // ASCII
Mesh.Algorithm = 6;         // Frontal-Delaunay (8, the quad variant, crashes Gmsh 4.8.4 here)
Mesh.RecombineAll = 1;      // quadrangles ...
Mesh.RecombinationAlgorithm = 1;  // ... by Blossom matching
Mesh.SubdivisionAlgorithm = 1;    // split leftovers: all quadrangles, no triangles
Mesh.ElementOrder = 1;
Mesh.MeshSizeMin = 0.5;
Mesh.MeshSizeMax = 0.5;

h = 0.5;  // target size before the all-quad subdivision halves it (m)

// Deck outline, counter-clockwise about +z.
Point(1) = {0, -1.5, 0, h};
Point(2) = {6, -1.5, 0, h};
Point(3) = {6,  1.5, 0, h};
Point(4) = {0,  1.5, 0, h};
Line(1) = {1, 2};
Line(2) = {2, 3};
Line(3) = {3, 4};
Line(4) = {4, 1};  // root edge at the wall

// Hatch: 1.0 m x 0.8 m opening between x = 3.5 and 4.5.
Point(5) = {3.5, -0.4, 0, h};
Point(6) = {4.5, -0.4, 0, h};
Point(7) = {4.5,  0.4, 0, h};
Point(8) = {3.5,  0.4, 0, h};
Line(5) = {5, 6};
Line(6) = {6, 7};
Line(7) = {7, 8};
Line(8) = {8, 5};

Curve Loop(1) = {1, 2, 3, 4};
Curve Loop(2) = {5, 6, 7, 8};
Plane Surface(1) = {1, 2};

// Points the model needs as nodes: four pump mounts and an absorber candidate, embedded in
// the deck so the mesh has nodes exactly there.
Point(11) = {1.2, -0.4, 0, h};
Point(12) = {1.8, -0.4, 0, h};
Point(13) = {1.8,  0.4, 0, h};
Point(14) = {1.2,  0.4, 0, h};
Point(15) = {5.4,  0.0, 0, h};
Point{11, 12, 13, 14, 15} In Surface{1};

Physical Curve("root") = {4};
Physical Surface("deck") = {1};
Physical Point("pump_mount_1") = {11};
Physical Point("pump_mount_2") = {12};
Physical Point("pump_mount_3") = {13};
Physical Point("pump_mount_4") = {14};
Physical Point("tmd_centre") = {15};
Physical Point("tmd_tip_pos_y") = {3};
Physical Point("tmd_tip_neg_y") = {2};

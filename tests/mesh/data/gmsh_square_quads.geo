// Unit square, 2 x 2 recombined quads; gmsh -2 -format msh41 gmsh_square_quads.geo (Gmsh 4.8.4).
Point(1) = {0,0,0,0.5}; Point(2) = {1,0,0,0.5}; Point(3) = {1,1,0,0.5}; Point(4) = {0,1,0,0.5};
Line(1) = {1,2}; Line(2) = {2,3}; Line(3) = {3,4}; Line(4) = {4,1};
Curve Loop(1) = {1,2,3,4}; Plane Surface(1) = {1};
Transfinite Curve{1,2,3,4} = 3; Transfinite Surface{1}; Recombine Surface{1};
Physical Surface("deck") = {1}; Physical Curve("root") = {4}; Physical Point("tip") = {3};

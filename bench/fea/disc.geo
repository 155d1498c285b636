// A flat disc for bench/fea/gmsh.sh: radius a = 10 mm, as the cap of
// cap.geo, meshed in quadrangles the same way. Physical groups: "rim" (the
// clamped edge, fix=rim:123456) and "film" (the whole surface: drive=film,
// radiate=film); the film's thickness and material are on the .model card.
//
// Regenerate (Gmsh 4.8.4, apt-get install gmsh; MSH 4.1, about 4,400 nodes):
//   gmsh -2 bench/fea/disc.geo -o bench/fea/disc.msh
// and the coarse mesh of tests/cli/gmsh-count.sh (element size x 2):
//   gmsh -2 bench/fea/disc.geo -clscale 2 -o tests/cli/gmsh-count/disc.msh
a = 10e-3;
lc = 0.3e-3;                   // element size
Point(1) = {0, 0, 0, lc};
Point(2) = {a, 0, 0, lc}; Point(3) = {0, a, 0, lc}; Point(4) = {-a, 0, 0, lc}; Point(5) = {0, -a, 0, lc};
Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5}; Circle(4) = {5, 1, 2};
Curve Loop(1) = {1, 2, 3, 4};  // counter-clockwise seen from +z: normals up
Plane Surface(1) = {1};
Physical Curve("rim") = {1, 2, 3, 4};
Physical Surface("film") = {1};
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;

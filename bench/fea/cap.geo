// A shallow spherical cap for bench/fea/gmsh.sh: base radius a = 10 mm,
// sag h = 1 mm (sphere radius R = (a^2 + h^2) / (2 h) = 50.5 mm), meshed in
// quadrangles. The film's thickness and material are on the .model card.
// Physical groups: "rim" (the clamped edge, fix=rim:123456) and "film" (the
// whole surface: drive=film, radiate=film).
//
// Regenerate (Gmsh 4.8.4, apt-get install gmsh; MSH 4.1, about 4,300 nodes):
//   gmsh -2 bench/fea/cap.geo -o bench/fea/cap.msh
// and the coarse mesh of tests/cli/gmsh-count.sh (element size x 2):
//   gmsh -2 bench/fea/cap.geo -clscale 2 -o tests/cli/gmsh-count/cap.msh
a = 10e-3;
h = 1e-3;
R = (a^2 + h^2) / (2 * h);
lc = 0.3e-3;                   // element size
Point(1) = {0, 0, h - R, lc};  // the sphere's centre
Point(2) = {0, 0, h, lc};      // apex
Point(3) = {0, 0, 0, lc};      // the rim's centre
Point(4) = {a, 0, 0, lc};
Point(5) = {0, a, 0, lc};
Point(6) = {-a, 0, 0, lc};
Point(7) = {0, -a, 0, lc};
Circle(1) = {4, 3, 5}; Circle(2) = {5, 3, 6}; Circle(3) = {6, 3, 7}; Circle(4) = {7, 3, 4};  // rim
Circle(5) = {2, 1, 4}; Circle(6) = {2, 1, 5}; Circle(7) = {2, 1, 6}; Circle(8) = {2, 1, 7};  // meridians
// four spherical triangles apex - rim, each loop counter-clockwise seen from
// +z, so that every element's normal points up (the sign of u_mean)
Curve Loop(1) = {5, 1, -6}; Surface(1) = {1} In Sphere {1};
Curve Loop(2) = {6, 2, -7}; Surface(2) = {2} In Sphere {1};
Curve Loop(3) = {7, 3, -8}; Surface(3) = {3} In Sphere {1};
Curve Loop(4) = {8, 4, -5}; Surface(4) = {4} In Sphere {1};
Physical Curve("rim") = {1, 2, 3, 4};
Physical Surface("film") = {1, 2, 3, 4};
// Frontal-Delaunay triangles recombined into quadrangles by Blossom: all
// quads here (msspice's S4 exports as CalculiX S4, which expands to bricks;
// S3 would expand to stiffer wedges). Gmsh 4.8.4 crashes meshing these
// sphere patches with the quad algorithm (Mesh.Algorithm = 8).
Mesh.Algorithm = 6;
Mesh.RecombineAll = 1;
Mesh.RecombinationAlgorithm = 1;

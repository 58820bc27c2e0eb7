// SPDX-License-Identifier: Apache-2.0
// Every bad input we tried, run through the real `rvr` binary: its exit code, its one line
// on stderr, and what it leaves on disk. docs/errors.md lists the same cases, one row each;
// the test fails when the two differ, and prints the table to paste.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "tests/common/run_rvr.h"
#include "tests/common/temp_files.h"

namespace rvr {
namespace {

struct ErrorCase {
  std::string what;                                        // the bad input, in words
  std::vector<std::pair<std::string, std::string>> files;  // written into DIR first
  std::string arguments;                                   // DIR stands for the case's folder
  int exit_code;
  std::string expected;  // a part of the first line rvr prints
  // An rvr command run first, for files a case cannot write as text (images); what it
  // writes counts as the case's own.
  std::string prepare = {};
  // Files of zero bytes written into DIR first, each of its size, sparse (truncate): large
  // files that take no room on disk.
  std::vector<std::pair<std::string, uint64_t>> sparse_files = {};
};

// x.png, and i.exr of triangle ids, as rvr render writes them.
const std::string kRenderedImages =
    "render gen:sphere --size 16x16 --out DIR/x.png --id-out DIR/i.exr";

const std::string kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
const std::string kTexturedTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf 1/1 2/1 3/1\n";

std::string face_of(int n) {
  std::string text;
  for (int i = 0; i < n; ++i)
    text += "v " + std::to_string(i) + " " + std::to_string(i % 2) + " 0\n";
  text += "f";
  for (int i = 1; i <= n; ++i) text += " " + std::to_string(i);
  return text + "\n";
}

std::string truncated_png() {
  return std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR\0\0\0\x10\0\0\0\x10\x08\x02\0\0\0\x90\x91h6",
                     33) +
         std::string("\0\0\0\x10IDATxxxx", 12);
}

// A results file of one repetition of configuration g/NAME from `host`, measured as
// `processes` processes.
std::string results_of(const std::string& host, const std::string& name, int processes) {
  return R"({"context": {"host_name": ")" + host +
         R"(", "rvr_machine": {"cpu_model": "CPU", "threads": 2}, "rvr_build": {"id": "1"}},
  "benchmarks": [{"name": "g/)" +
         name + R"(", "run_type": "iteration", "repetition_index": 0,
    "real_time": 1.0, "rvr_config": {"group": "g", "processes": )" +
         std::to_string(processes) + R"(, "frames": 2, "warmup": 1}}]})";
}

std::string json_scene(const std::string& rest) {
  return "{\"meshes\": [{\"source\": \"gen:sphere?tris=100\"}]" + rest + "}\n";
}

// A results file of `rvr bench` with one entry of this name.
std::string results_file(const std::string& name) {
  return "{\"context\": {\"rvr_build\": {\"id\": \"b\"}}, \"benchmarks\": [{\"name\": \"" + name +
         "\", \"run_name\": \"" + name + "\"}]}\n";
}

const std::vector<ErrorCase>& cases() {
  const std::string out = " --size 16x16 --out DIR/x.png";
  static const std::vector<ErrorCase> all = {
      // scene files
      {"a scene file that does not exist", {}, "render DIR/none.obj" + out, 1, "no such file"},
      {"a scene of an unknown kind",
       {{"a.ply", "ply\n"}},
       "render DIR/a.ply" + out,
       1,
       "unknown scene kind"},
      {"an OBJ number that is not one",
       {{"bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 oops\nf 1 2 3\n"}},
       "render DIR/bad.obj" + out,
       1,
       "bad.obj:3: 'oops' is not a finite number"},
      {"an OBJ coordinate nan",
       {{"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"}},
       "render DIR/nan.obj" + out,
       1,
       "nan.obj:2"},
      {"an OBJ coordinate beyond 1e9",
       {{"far.obj", "v 0 0 0\nv 2e9 0 0\nv 0 1 0\nf 1 2 3\n"}},
       "render DIR/far.obj" + out,
       1,
       "far.obj:2: coordinate 2e9 exceeds"},
      {"an OBJ coordinate of exactly 1e9 (the automatic camera would stand beyond it)",
       {{"e9.obj", "v 0 0 0\nv 1e9 0 0\nv 0 1 0\nf 1 2 3\n"}},
       "render DIR/e9.obj" + out,
       1,
       "the automatic camera cannot frame"},
      {"an OBJ whose vertices all coincide",
       {{"same.obj", "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"}},
       "render DIR/same.obj" + out,
       1,
       "every vertex lies at one point"},
      {"an OBJ face index out of range",
       {{"idx.obj", kTriangle + "f 1 2 4\n"}},
       "render DIR/idx.obj" + out,
       1,
       "idx.obj:4: vertex index 4 is out of range"},
      {"an OBJ face of two vertices",
       {{"two.obj", kTriangle + "f 1 2\n"}},
       "render DIR/two.obj" + out,
       1,
       "two.obj:4: a face needs at least three vertices"},
      {"an OBJ face of 4097 vertices",
       {{"big.obj", face_of(4097)}},
       "render DIR/big.obj" + out,
       1,
       "big.obj:4098: a face of 4097 vertices: at most 4096"},
      {"an OBJ of random bytes",
       {{"random.obj", std::string("\x7f\x45\x4c\x46\x02\x01\x01", 7)}},
       "render DIR/random.obj" + out,
       1,
       "random.obj:1: byte 0x02 is not text"},
      {"an OBJ of zero bytes",
       {{"empty.obj", ""}},
       "render DIR/empty.obj" + out,
       1,
       "empty.obj: is empty"},
      {"an OBJ with vertices but no faces",
       {{"nofaces.obj", kTriangle}},
       "render DIR/nofaces.obj" + out,
       1,
       "nofaces.obj: has no faces (3 vertices)"},
      {"an MTL colour nan",
       {{"m.mtl", "newmtl red\nKd nan 0 0\n"},
        {"m.obj", "mtllib m.mtl\nusemtl red\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/m.obj" + out,
       1,
       "m.mtl:2: 'nan' is not a finite number"},
      {"an MTL value below zero",
       {{"m.mtl", "newmtl red\nKd 1 0 0\nKs -0.5 0 0\n"},
        {"m.obj", "mtllib m.mtl\nusemtl red\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/m.obj" + out,
       1,
       "m.mtl:3: Ks -0.5 is negative"},
      {"an MTL file that does not exist",
       {{"m.obj", "mtllib absent.mtl\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/m.obj" + out,
       1,
       "m.obj:1: material library 'absent.mtl' not found"},
      {"a usemtl the MTL lacks",
       {{"m.mtl", "newmtl red\nKd 1 0 0\n"},
        {"m.obj", "mtllib m.mtl\nusemtl blue\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/m.obj" + out,
       1,
       "m.obj:2: material 'blue' not found"},
      {"a corrupt texture (a truncated PNG)",
       {{"t.png", truncated_png()},
        {"t.mtl", "newmtl t\nmap_Kd t.png\n"},
        {"t.obj", "mtllib t.mtl\nusemtl t\n" + kTexturedTriangle}},
       "render DIR/t.obj" + out,
       1,
       "t.png: cannot read image"},
      {"a texture that does not exist (a warning; the material's Kd is used)",
       {{"t.mtl", "newmtl t\nKd 1 0 0\nmap_Kd nowhere.png\n"},
        {"t.obj", "mtllib t.mtl\nusemtl t\n" + kTexturedTriangle}},
       "render DIR/t.obj" + out,
       0,
       "t.mtl: material 't': texture 'nowhere.png' not found"},
      {"the same, under --strict",
       {{"t.mtl", "newmtl t\nKd 1 0 0\nmap_Kd nowhere.png\n"},
        {"t.obj", "mtllib t.mtl\nusemtl t\n" + kTexturedTriangle}},
       "render DIR/t.obj --strict" + out,
       1,
       "(an error under --strict)"},
      {"a usemtl with no mtllib (a warning; the default material is used)",
       {{"u.obj", "usemtl red\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/u.obj" + out,
       0,
       "u.obj:1: usemtl 'red' with no mtllib"},
      {"an OBJ vertex of seven numbers",
       {{"v7.obj", "v 0 0 0 1 0 0 0.5\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"}},
       "render DIR/v7.obj" + out,
       1,
       "v7.obj:1: a vertex is 'v x y z', 'v x y z w' or 'v x y z r g b'; this one has 7"},
      {"an OBJ with CR-only line ends (read line by line; an error names its line)",
       {{"cr.obj", "v 0 0 0\rv 1 0 0\rv 0 1 oops\rf 1 2 3\r"}},
       "render DIR/cr.obj" + out,
       1,
       "cr.obj:3: 'oops' is not a finite number"},
      {"an OBJ face corner of four parts",
       {{"c4.obj", kTriangle + "vt 0 0\nvn 0 0 1\nf 1/1/1/1 2 3\n"}},
       "render DIR/c4.obj" + out,
       1,
       "c4.obj:6: face corner '1/1/1/1' has more than three parts"},
      {"an OBJ whose vertices coincide as floats (1e8 and 1e8 + 1)",
       {{"f.obj", "v 1e8 0 0\nv 100000001 0 0\nv 1e8 0 0\nf 1 2 3\n"}},
       "render DIR/f.obj" + out,
       1,
       "as 32-bit floats: the scene has no extent to frame"},
      {"an MTL of random bytes",
       {{"b.mtl", std::string("newmtl a\n\x01\x02", 11)},
        {"b.obj", "mtllib b.mtl\nusemtl a\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/b.obj" + out,
       1,
       "b.mtl:2: byte 0x01 is not text: this is not an MTL file"},
      {"OBJ vertex colours (a warning; the material's colour is used)",
       {{"vc.obj", "v 0 0 0 1 0 0\nv 1 0 0 1 0 0\nv 0 1 0 1 0 0\nf 1 2 3\n"}},
       "render DIR/vc.obj" + out,
       0,
       "vc.obj:1: 3 vertices carry colours (v x y z r g b), which rvr does not draw"},
      {"an MTL colour of two numbers (a warning; blue is read as 0)",
       {{"k.mtl", "newmtl a\nKd 1 0\n"},
        {"k.obj", "mtllib k.mtl\nusemtl a\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/k.obj" + out,
       0,
       "k.mtl:2: Kd 1 0 has two numbers; read as 1 0 0"},
      {"an MTL material defined twice (a warning; the first is used)",
       {{"d.mtl", "newmtl a\nKd 1 0 0\nnewmtl a\nKd 0 1 0\n"},
        {"d.obj", "mtllib d.mtl\nusemtl a\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/d.obj" + out,
       0,
       "d.mtl:3: material 'a' is defined again (first at line 1)"},
      {"map_Kd with -s and -o (a warning; the texture is drawn unscaled)",
       {{"t.mtl", "newmtl t\nmap_Kd -s 2 2 1 -o 0.5 0 0 nowhere.png\n"},
        {"t.obj", "mtllib t.mtl\nusemtl t\n" + kTexturedTriangle}},
       "render DIR/t.obj" + out,
       0,
       "t.mtl: material 't': map_Kd's -s and -o (texture scale and offset) are not applied"},
      {"an OBJ whose triangles are all degenerate (a warning; the image is background)",
       {{"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"}},
       "render DIR/flat.obj" + out,
       0,
       "flat.obj: no sample of the image sees a triangle"},
      {"the same, under --strict",
       {{"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"}},
       "render DIR/flat.obj --strict" + out,
       1,
       "(an error under --strict)"},
      {"a comparison of two images that show nothing",
       {{"flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n"}},
       "compare DIR/flat.obj --size 16x16 --out DIR/c",
       3,
       "FAIL: no sample of either image sees a triangle, so nothing was compared"},
      {"faces of a textured material without texture coordinates (a warning)",
       {{"t.mtl", "newmtl t\nmap_Kd wood.png\n"},
        {"t.obj", "mtllib t.mtl\nusemtl t\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/t.obj" + out,
       0,
       "t.obj:6: 1 face of textured material 't' has no texture coordinates (vt)",
       "render gen:sphere --size 4x4 --out DIR/wood.png"},
      {"a material library path from another machine (a warning; the file beside it is used)",
       {{"m.mtl", "newmtl red\nKd 1 0 0\n"},
        {"m.obj", "mtllib C:\\Users\\me\\m.mtl\nusemtl red\n" + kTriangle + "f 1 2 3\n"}},
       "render DIR/m.obj" + out,
       0,
       "m.obj:1: material library path 'C:\\Users\\me\\m.mtl' is not on this machine; using"},
      // JSON scenes
      {"a JSON syntax error",
       {{"s.json", "{\n\"meshes\": [\n}\n"}},
       "render DIR/s.json" + out,
       1,
       "s.json:3: invalid JSON"},
      {"a JSON number that overflows",
       {{"s.json", json_scene(",\n\"camera\": {\"fov\": 1e999}")}},
       "render DIR/s.json" + out,
       1,
       "s.json:2: invalid JSON: number overflow parsing '1e999'"},
      {"a JSON key given twice",
       {{"s.json", json_scene(", \"shading\": \"flat\", \"shading\": \"id\"")}},
       "render DIR/s.json" + out,
       1,
       "key 'shading' is given twice"},
      {"a JSON field nobody knows",
       {{"s.json", json_scene(", \"camra\": {}")}},
       "render DIR/s.json" + out,
       1,
       "unknown field 'camra'"},
      {"a JSON scene with no meshes",
       {{"s.json", "{\"meshes\": []}"}},
       "render DIR/s.json" + out,
       1,
       "meshes: expected a non-empty array"},
      {"a JSON scale of zero",
       {{"s.json", "{\"meshes\": [{\"source\": \"gen:sphere\", \"scale\": 0}]}"}},
       "render DIR/s.json" + out,
       1,
       "scale: must be non-zero"},
      {"a JSON camera whose fov is out of range",
       {{"s.json", json_scene(", \"camera\": {\"fov\": 200}")}},
       "render DIR/s.json" + out,
       1,
       "fov must lie in (0, 180)"},
      {"a JSON light without a type",
       {{"s.json", json_scene(", \"lights\": [{\"position\": [0, 0, 1]}]")}},
       "render DIR/s.json" + out,
       1,
       "lights[0].type: a light needs a type: \"point\" or \"directional\""},
      {"a JSON camera whose up is zero",
       {{"s.json", json_scene(", \"camera\": {\"up\": [0, 0, 0]}")}},
       "render DIR/s.json" + out,
       1,
       "camera: up is (0, 0, 0); it must be a direction"},
      {"a JSON camera near below 1e-6",
       {{"s.json", json_scene(", \"camera\": {\"near\": 9.99e-7, \"far\": 1}")}},
       "render DIR/s.json" + out,
       1,
       "camera: near 9.99e-07 and far 1 span too much depth: need near >= 1e-06"},
      {"a JSON diffuse colour above 1 (a warning; drawn as given)",
       {{"s.json",
         "{\"meshes\": [{\"source\": \"gen:sphere?tris=100\", \"material\": {\"kd\": [2, 0, "
         "0]}}]}"}},
       "render DIR/s.json" + out,
       0,
       "meshes[0].material.kd: a diffuse reflectance above 1"},
      // the command line
      {"no subcommand", {}, "", 2, "A subcommand is required"},
      {"an option nobody knows",
       {},
       "render gen:sphere --frobnicate" + out,
       2,
       "The following argument was not expected: --frobnicate"},
      {"--size 0x0",
       {},
       "render gen:sphere --size 0x0 --out DIR/x.png",
       2,
       "--size 0x0: each side must be 1 to"},
      {"--size too large",
       {},
       "render gen:sphere --size 100000x100000 --out DIR/x.png",
       2,
       "each side must be 1 to"},
      {"--spp 2",
       {},
       "render gen:sphere --spp 2" + out,
       2,
       "samples per pixel must be 1, 4 or 16, got 2"},
      {"--threads -1", {}, "render gen:sphere --threads -1" + out, 2, "--threads must be 0"},
      {"--repeat 0", {}, "render gen:sphere --repeat 0" + out, 2, "--repeat must be 1 to 1000"},
      {"--warmup -1", {}, "render gen:sphere --warmup -1" + out, 2, "--warmup must be 0 to 1000"},
      {"an unknown renderer", {}, "render gen:sphere -r raycast:magic" + out, 2, "raycast:magic"},
      {"an unknown shading mode",
       {},
       "render gen:sphere --shading toon" + out,
       2,
       "--shading: unknown mode 'toon'"},
      {"an unknown renderer option",
       {},
       "render gen:sphere -r raycast:embree --option nonsense=1" + out,
       2,
       "nonsense"},
      {"raycast:embree's ray order on a rasterizer",
       {},
       "render gen:sphere -r raster:tiled --option mode=shuffled" + out,
       2,
       "unknown option 'mode'"},
      {"--deferred on a ray caster",
       {},
       "render gen:sphere -r raycast:embree --deferred" + out,
       2,
       "--deferred is a raster option"},
      {"--wireframe on a ray caster",
       {},
       "render gen:sphere -r raycast:grid --wireframe dda" + out,
       2,
       "--wireframe is a raster option"},
      {"a scene whose grid would exceed raycast:grid's 2^28 triangle references",
       {},
       "render 'gen:soup?tris=12000&size=10' -r raycast:grid --option density=64" + out,
       1,
       "over its limit of 2^28"},
      {"--shadows on a rasterizer",
       {},
       "render gen:sphere -r raster:tiled --shadows" + out,
       2,
       "--shadows needs a ray caster"},
      {"--stream on a ray caster",
       {},
       "render gen:sphere -r raycast:embree --stream" + out,
       2,
       "cannot render a stream"},
      {"an unknown generator", {}, "render gen:cube" + out, 1, "gen:cube"},
      {"a generator parameter given twice",
       {},
       "render 'gen:sphere?tris=10&tris=20'" + out,
       1,
       "parameter tris is given twice"},
      {"a comparison of one renderer (a stray comma)",
       {},
       "compare gen:sphere --renderers raycast:embree, --size 16x16 --out DIR/c",
       2,
       "--renderers raycast:embree: a comparison needs two renderers or more"},
      {"an image format from no extension",
       {},
       "render gen:sphere --size 16x16 --out DIR/x",
       2,
       "--out: DIR/x: has no extension to tell the image format"},
      {"viz lines with a negative radius",
       {},
       "viz lines --radius -1 --out DIR/x.png",
       2,
       "--radius: expected a whole number 2 to 64, got '-1'"},
      {"viz lines at zoom 0", {}, "viz lines --zoom 0 --out DIR/x.png", 2, "--zoom: expected"},
      {"viz order of no frames",
       {},
       "viz order gen:sphere --frames 0 --out DIR/x.gif",
       2,
       "--frames: expected a whole number 2 to 240, got '0'"},
      {"viz grid's pixel outside the image",
       {},
       "viz grid gen:sphere --pixel 500,500 --out DIR/x.png",
       2,
       "--pixel 500,500 is outside the 240x180 image"},
      {"viz clip's near plane at -5",
       {},
       "viz clip gen:sphere --near -5 --out DIR/x.png",
       2,
       "--near: expected a finite number > 0, got '-5'"},
      {"viz clip's near plane at 0", {}, "viz clip gen:sphere --near 0 --out DIR/x.png", 2, "'0'"},
      {"viz clip's near plane NaN",
       {},
       "viz clip gen:sphere --near nan --out DIR/x.png",
       2,
       "'nan'"},
      {"a colour image of triangle ids (DIR/i.exr, as rvr render --id-out writes it)",
       {},
       "compare gen:sphere --image DIR/i.exr --size 16x16 --out DIR/c",
       1,
       "i.exr: holds 1 uint channel (id) in an EXR: triangle ids or other data, not colour",
       kRenderedImages},
      {"a depth image that is a picture (an 8-bit PNG)",
       {},
       "compare gen:sphere --image DIR/x.png --id-image DIR/i.exr --depth-image DIR/x.png "
       "--size 16x16 --out DIR/c",
       1,
       "x.png: depth image holds 3 uint8 channels (R, G, B) in a PNG; expected an EXR",
       kRenderedImages},
      {"a depth image of triangle ids",
       {},
       "compare gen:sphere --image DIR/x.png --id-image DIR/i.exr --depth-image DIR/i.exr "
       "--size 16x16 --out DIR/c",
       1,
       "i.exr: depth image holds 1 uint channel (id) in an EXR; expected an EXR of float",
       kRenderedImages},
      {"a report of a directory",
       {},
       "report DIR --out DIR/r",
       1,
       "DIR: is a directory, expected a results file (results.json, as rvr bench writes it)"},
      {"a report of a results file that is not JSON",
       {{"results.json", "{\"context\": {},\n\"benchmarks\": [\n"}},
       "report DIR/results.json --out DIR/r",
       1,
       "results.json:3: invalid JSON"},
      {"a sweep file that is a directory",
       {},
       "bench --sweep DIR --list",
       1,
       "DIR: is a directory, expected a sweep file"},
      {"an image checked against two renderers",
       {},
       "compare gen:sphere --image DIR/none.png --renderers raycast:embree,raster:tiled "
       "--size 16x16 --out DIR/c",
       2,
       "--image is checked against one reference renderer; --renderers names 2"},
      {"a performance report against a baseline with no configuration in common",
       {{"old.json", results_file("a/raster:tiled")}, {"new.json", results_file("b/raster:tiled")}},
       "report --out DIR/r --baseline DIR/old.json -- DIR/new.json",
       1,
       "no configuration is in both the baseline (DIR/old.json) and the results (DIR/new.json)"},
      // teaching views
      {"an unknown theme", {}, "viz lines --theme sepia --out DIR/x.png", 2, "--theme"},
      {"a heat map asked for as SVG (only the memory chart is drawn in shapes)",
       {},
       "viz cost gen:sphere --size 16x16 --out DIR/x.svg",
       2,
       "--out: DIR/x.svg: no image format that OpenImageIO writes has the extension .svg"},
      {"a mismatch picture of a folder that rvr compare did not write",
       {},
       "viz mismatch DIR --out DIR/x.png",
       1,
       "report.json: cannot read it"},
      {"a mismatch picture of a comparison the report lacks",
       {{"report.json", "{\"comparisons\": {\"raycast:embree vs raster:tiled\": {}}}\n"}},
       "viz mismatch DIR --comparison 'a vs b' --out DIR/x.png",
       1,
       "--comparison 'a vs b' is not in DIR/report.json"},
      {"a mismatch picture whose images are missing",
       {{"report.json", "{\"comparisons\": {\"raycast:embree vs raster:tiled\": {}}}\n"}},
       "viz mismatch DIR --out DIR/x.png",
       1,
       "raycast_embree.png: missing"},
      {"an OBJ larger than the memory budget (read, it would not fit)",
       {},
       "render DIR/big.obj --max-memory 1G" + out,
       1,
       "big.obj: the file is 2.0 GiB, more than the memory budget of 1.0 GiB (--max-memory)",
       "",
       {{"big.obj", uint64_t(2) << 30}}},
      // the teaching views
      {"a cost view's colour range that is empty",
       {},
       "viz cost gen:sphere --range 5,2" + out,
       2,
       "--range MIN,MAX needs 0 <= MIN < MAX, got 5,2"},
      {"a logarithmic colour range that ends at 1",
       {},
       "viz cost gen:sphere --log --range 0,1" + out,
       2,
       "--range with --log needs MAX above 1"},
      {"a cost set's panel with two measures",
       {},
       "viz cost-set gen:sphere raster:tiled/depth/edges" + out,
       2,
       "expected RENDERER[/MEASURE][/deferred]"},
      {"an order animation's frames shown for no time",
       {},
       "viz order gen:sphere --delay 0 --size 16x16 --out DIR/x.gif",
       2,
       "--delay must be 0.02 to 60 seconds, got 0"},
      // the performance sweep
      {"a sweep group of no processes",
       {{"s.json", R"({"groups": [{"name": "g", "axis": "triangles", "scene": "gen:sphere",
           "n": [1], "size": ["8x8"], "spp": [1], "processes": 0, "frames": 1, "warmup": 0,
           "stream": false, "renderers": ["raster:tiled"]}]})"}},
       "bench --sweep DIR/s.json --list --out DIR/b",
       1,
       "group g: \"processes\" must be 1 to 1000, got 0"},
      {"--until-stable over 100%",
       {},
       "bench --until-stable=150 --list --out DIR/b",
       2,
       "--until-stable must be a CV of 0 to 100 (%), got 150"},
      {"results of two machines merged",
       {{"a.json", results_of("here", "x", 2)}, {"b.json", results_of("there", "y", 2)}},
       "report DIR/a.json DIR/b.json --out DIR/r",
       1,
       "comes from another machine"},
      {"results of other repeat settings merged",
       {{"a.json", results_of("here", "x", 2)}, {"b.json", results_of("here", "y", 5)}},
       "report DIR/a.json DIR/b.json --out DIR/r",
       1,
       "results of different repeat settings are not comparable"},
  };
  return all;
}

struct Answer {
  int exit_code;
  // the first line that says rvr's error or warning, or a comparison's verdict; DIR for the
  // folder
  std::string line;
  std::string left;  // files in DIR after the run, besides the case's own
};

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

Answer run_case(const ErrorCase& c) {
  testing::TempFolder dir;
  for (const auto& [name, text] : c.files) dir.write(name, text);
  for (const auto& [name, bytes] : c.sparse_files)
    std::filesystem::resize_file(dir.write(name, ""), bytes);
  const std::string root = dir.path("");
  const std::string folder = root.substr(0, root.size() - 1);  // without the trailing '/'
  if (!c.prepare.empty()) {
    const testing::CommandResult prepared =
        testing::run_rvr(RVR_BINARY, replace_all(c.prepare, "DIR", folder));
    EXPECT_EQ(prepared.exit_code, 0) << c.prepare << "\n" << prepared.output;
  }
  const std::vector<std::string> own = dir.files();
  const testing::CommandResult result =
      testing::run_rvr(RVR_BINARY, replace_all(c.arguments, "DIR", folder));
  const std::string& output = result.output;
  Answer a{result.exit_code, "", ""};
  std::istringstream lines(output);
  std::string first;
  for (std::string line; std::getline(lines, line);) {
    if (first.empty()) first = line;
    if (line.starts_with("rvr: error: ") || line.starts_with("rvr: warning: ") ||
        line.starts_with("PASS: ") || line.starts_with("WARN: ") || line.starts_with("FAIL: ")) {
      a.line = line;
      break;
    }
  }
  if (a.line.empty()) a.line = first;
  a.line = replace_all(a.line, folder, "DIR");
  for (const std::string& f : dir.files())
    if (std::find(own.begin(), own.end(), f) == own.end())
      a.left += (a.left.empty() ? "" : ", ") + f;
  if (a.left.empty()) a.left = "nothing";
  return a;
}

std::vector<Answer> answers() {
  std::vector<Answer> out;
  for (const ErrorCase& c : cases()) out.push_back(run_case(c));
  return out;
}

std::string table_row(const ErrorCase& c, const Answer& a) {
  auto cell = [](std::string s) { return replace_all(replace_all(s, "|", "\\|"), "`", "'"); };
  const std::string command = c.arguments.empty() ? "rvr" : "rvr " + c.arguments;
  return "| " + cell(c.what) + " | `" + cell(command) + "` | " + std::to_string(a.exit_code) +
         " | `" + cell(a.line) + "` | " + a.left + " |";
}

// One test, so that the cases run once (each one starts rvr, some load a scene).
TEST(ErrorCases, EachAnswersAsDocsErrorsMdSays) {
  // Step 1: each case's exit code, line and files.
  const std::vector<Answer> answered = answers();
  for (size_t i = 0; i < cases().size(); ++i) {
    const ErrorCase& c = cases()[i];
    const Answer& a = answered[i];
    SCOPED_TRACE(c.what + ": rvr " + c.arguments);
    EXPECT_EQ(a.exit_code, c.exit_code) << a.line;
    EXPECT_NE(a.line.find(c.expected), std::string::npos)
        << "expected '" << c.expected << "' in: " << a.line;
    // bad input or a misused command line leaves nothing; a render its image, a comparison
    // (passed or failed) its images and report
    if (c.exit_code == 1 || c.exit_code == 2)
      EXPECT_EQ(a.left, "nothing");
    else if (c.arguments.starts_with("render "))
      EXPECT_EQ(a.left, "x.png");
    else
      EXPECT_NE(a.left.find("c/report.md"), std::string::npos) << a.left;
  }
  // Step 2: docs/errors.md's table is these answers.
  std::ifstream in(std::string(RVR_SOURCE_DIR) + "/docs/errors.md");
  ASSERT_TRUE(in) << "docs/errors.md is missing";
  std::vector<std::string> documented;
  bool in_table = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "<!-- cases: begin -->")
      in_table = true;
    else if (line == "<!-- cases: end -->")
      in_table = false;
    else if (in_table && line.starts_with("| ") && !line.starts_with("| bad input") &&
             !line.starts_with("|---"))
      documented.push_back(line);
  }
  std::vector<std::string> expected;
  std::string table;
  for (size_t i = 0; i < cases().size(); ++i) {
    expected.push_back(table_row(cases()[i], answered[i]));
    table += expected.back() + "\n";
  }
  EXPECT_EQ(documented, expected) << "docs/errors.md's table should read:\n" << table;
}

}  // namespace
}  // namespace rvr

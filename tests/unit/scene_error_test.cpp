// One scene file per error the parser reports. Each must fail with a single
// line "SCENE:LINE: ..." naming the key (or the thing) at fault. Every case
// is its own ctest entry (a value-parameterised suite).
//
// Cases edit one section of a small valid scene whose sections sit on fixed
// lines: camera 2, materials 3, shapes 4, lights 5, render 6.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/scene/scene_parser.h"
#include "spectral/data_directory.h"
#include "spectral/input_error.h"
#include "support/builtin_catalog.h"
#include "support/temp_folder.h"

namespace phosphor {
namespace {

const std::string kCamera = R"("position": [0, 1, 5], "look_at": [0, 1, 0])";
const std::string kMaterials = R"("white": {"type": "diffuse", "reflectance": 0.8})";
const std::string kShapes = R"({"type": "sphere", "material": "white"})";
const std::string kLights =
    R"({"type": "point", "position": [0, 4, 0], "emission": {"spectrum": "D65", "flux_lm": 100}})";
const std::string kRender = R"("spp": 4)";
const std::string kIdentity = "[1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]";

// Which part of the scene a case replaces ('t': the whole text).
struct ErrorCase {
  const char* name;
  char section;
  std::string content;
  int line;
  std::string fragment;  // "$DIR" stands for the scene's folder
};

std::string sceneText(const ErrorCase& c) {
  if (c.section == 't') return c.content;
  auto pick = [&](char s, const std::string& fallback) {
    return c.section == s ? c.content : fallback;
  };
  return "{\n\"camera\": {" + pick('c', kCamera) + "},\n\"materials\": {" +
         pick('m', kMaterials) + "},\n\"shapes\": [" + pick('s', kShapes) +
         "],\n\"lights\": [" + pick('l', kLights) + "],\n\"render\": {" + pick('r', kRender) +
         "}\n}\n";
}

std::string material(const std::string& body) { return "\"white\": {" + body + "}"; }
std::string diffuse(const std::string& reflectance) {
  return material("\"type\": \"diffuse\", \"reflectance\": " + reflectance);
}
std::string glass(const std::string& ior) {
  return material("\"type\": \"dielectric\", \"ior\": " + ior);
}
std::string sphereWith(const std::string& extra) {
  return R"({"type": "sphere", "material": "white", )" + extra + "}";
}
std::string pointEmission(const std::string& emission) {
  return R"({"type": "point", "position": [0, 4, 0], "emission": )" + emission + "}";
}
std::string spot(const std::string& extra) {
  return R"({"type": "spot", "position": [0, 4, 0], "emission": {"spectrum": "D65", "flux_lm": 100}, )" +
         extra + "}";
}

const std::vector<ErrorCase> kCases = {
    // ---- the document and its top level
    {"SyntaxErrorMissingComma", 't', "{\n\"camera\": {}\n\"shapes\": []\n}", 3, "(a missing comma?)"},
    {"SyntaxErrorTrailingComma", 't', "{\n\"camera\": {},\n}", 3, "(a trailing comma?)"},
    {"DuplicateKey", 't', "{\n\"camera\": {},\n\"camera\": {}\n}", 3,
     "duplicate key 'camera' (first given on line 2)"},
    {"NotAnObject", 't', "\n[1, 2]\n", 2, "the document must be a JSON object"},
    {"EmptyFile", 't', "\n\n", 0, "the file is empty"},
    {"UnknownTopLevelKey", 't', "{\n\"camera\": {},\n\"lihgts\": [],\n\"shapes\": []}", 3,
     "unknown key 'lihgts' in the top level (expected one of: camera, render, materials, shapes, lights, sensors)"},
    {"MissingCamera", 't', "{\n\"shapes\": []\n}", 1, "missing required key 'camera' in the top level"},
    {"CameraNotAnObject", 't', "{\n\"camera\": [1],\n\"shapes\": []\n}", 2,
     "key 'camera' must be an object, found an array"},
    {"MissingShapes", 't', "{\n\"camera\": {}\n}", 1, "missing required key 'shapes' in the top level"},
    {"EmptyShapes", 't', "{\n\"camera\": {},\n\"shapes\": [\n]\n}", 3, "key 'shapes' is empty"},
    {"ShapesNotAnArray", 't', "{\n\"camera\": {},\n\"shapes\": {}\n}", 3,
     "key 'shapes' must be an array, found an object"},
    {"LightsNotAnArray", 't',
     "{\n\"camera\": {},\n\"materials\": {\"w\": {\"type\": \"diffuse\", \"reflectance\": 0.5}},\n"
     "\"shapes\": [{\"type\": \"sphere\", \"material\": \"w\"}],\n\"lights\": {}\n}",
     5, "key 'lights' must be an array, found an object"},

    // ---- camera
    {"UnknownCameraKey", 'c', kCamera + R"(, "fvo": 30)", 2,
     "unknown key 'fvo' in camera (expected one of: type, position, look_at, up, fov"},
    {"FovNotANumber", 'c', R"("fov": "wide")", 2, "key 'fov' must be a number, found a string"},
    {"FovOutOfRange", 'c', R"("fov": 200)", 2, "key 'fov' must be in (0, 180), found 200"},
    {"UnknownCameraType", 'c', R"("type": "fisheye")", 2,
     "key 'type' must be one of: pinhole, thin_lens (found 'fisheye')"},
    {"ApertureOnPinhole", 'c', R"("aperture_radius": 0.1)", 2,
     "key 'aperture_radius' is for thin_lens cameras"},
    {"FocusDistanceOnPinhole", 'c', R"("type": "pinhole", "focus_distance": 3)", 2,
     "key 'focus_distance' is for thin_lens cameras"},
    {"ThinLensWithoutFocusDistance", 'c', R"("type": "thin_lens", "aperture_radius": 0.1)", 2,
     "missing required key 'focus_distance' in camera"},
    {"ThinLensApertureNotPositive", 'c',
     R"("type": "thin_lens", "aperture_radius": -1, "focus_distance": 2)", 2,
     "key 'aperture_radius' must be in (0, 1e+18], found -1"},
    {"ThinLensApertureBeyondAFloatScene", 'c',
     R"("type": "thin_lens", "aperture_radius": 1e30, "focus_distance": 1)", 2,
     "key 'aperture_radius' must be in (0, 1e+18], found 1e+30"},
    {"PositionBeyondAFloatScene", 'c', R"("position": [0, 1e200, 0])", 2,
     "'camera.position[1]' is 1e+200, beyond the 1e18 a scene's vectors may hold"},
    {"ResolutionWrongLength", 'c', R"("resolution": [640])", 2,
     "key 'resolution' must be an array of 2 integers, found 1 element"},
    {"ResolutionNotInteger", 'c', R"("resolution": [640, 480.5])", 2,
     "'camera.resolution[1]' must be an integer, found the number 480.5"},
    {"ResolutionZero", 'c', R"("resolution": [640, 0])", 2,
     "'camera.resolution[1]' must be at least 1, found 0"},
    {"CropOutsideTheImage", 'c', R"("resolution": [100, 100], "crop": [0, 0, 200, 100])", 2,
     "key 'crop' [x0, y0, x1, y1] must satisfy 0 <= x0 < x1 <= 100"},
    {"CameraLooksAtItself", 'c', R"("position": [1, 1, 1], "look_at": [1, 1, 1])", 2,
     "the camera looks at its own position"},
    {"UpParallelToView", 'c', R"("position": [0, 0, 0], "look_at": [0, 5, 0])", 2,
     "the camera's 'up' is zero or parallel to its view direction"},
    {"PositionWrongType", 'c', R"("position": "origin")", 2,
     "key 'position' must be an array of 3 numbers, found a string"},
    {"UnknownSensor", 'c', R"("sensor": "CIE1931")", 2,
     "unknown sensor 'CIE1931' (did you mean 'CIE1931-2'?); built-in sensors: CIE1931-2"},
    {"SensorIsAnIlluminant", 'c', R"("sensor": "D65")", 2,
     "'D65' is a built-in illuminant, not a sensor"},
    {"ExposureNotPositive", 'c', R"("exposure": 0)", 2, "key 'exposure' must be positive, found 0"},

    // ---- render settings
    {"SppZero", 'r', R"("spp": 0)", 6, "key 'spp' must be at least 1, found 0"},
    {"SppNotAnInteger", 'r', R"("spp": 6.5)", 6, "key 'spp' must be an integer, found the number 6.5"},
    {"MaxDepthZero", 'r', R"("max_depth": 0)", 6, "key 'max_depth' must be at least 1, found 0"},
    {"NegativeSeed", 'r', R"("seed": -1)", 6, "key 'seed' must be in [0, 4294967295], found -1"},
    {"UnknownIntegrator", 'r', R"("integrator": "bdpt")", 6,
     "key 'integrator' must be one of: path, reuse (found 'bdpt')"},
    {"UnknownWavelengthSampler", 'r', R"("wavelengths": "uniform")", 6,
     "key 'wavelengths' must be one of: hero, visible, cmis (found 'uniform')"},
    {"UnknownDispersion", 'r', R"("dispersion": "ignore")", 6,
     "key 'dispersion' must be one of: mis, terminate (found 'ignore')"},
    {"ReuseBlockTooLarge", 'r', R"("reuse_block": 9)", 6, "reuse_block"},
    {"UnknownRenderKey", 'r', R"("sp": 4)", 6,
     "unknown key 'sp' in render (expected one of: spp, max_depth, seed, integrator, reuse_block, branches, wavelengths, cmis_epsilon, dispersion)"},

    // ---- materials
    {"UnknownMaterialType", 'm', material(R"("type": "plastic")"), 3,
     "key 'type' must be one of: diffuse, conductor, dielectric, fluorescent (found 'plastic')"},
    {"MissingMaterialType", 'm', material(R"("reflectance": 0.5)"), 3,
     "missing required key 'type' in materials.white"},
    {"MaterialNotAnObject", 'm', R"("white": "diffuse")", 3,
     "key 'white' must be an object, found a string"},
    {"MissingReflectance", 'm', material(R"("type": "diffuse")"), 3,
     "materials.white needs one of the keys: reflectance, texture"},
    {"TextureAndReflectance", 'm',
     material(R"("type": "diffuse", "reflectance": 0.5, "texture": "wood.png")"), 3,
     "keys 'reflectance' and 'texture' in materials.white are alternatives"},
    {"TextureFileMissing", 'm', material(R"("type": "diffuse", "texture": "wood.png")"), 3,
     "key 'texture': texture file 'wood.png' not found (looked for $DIR/wood.png)"},
    {"TextureNotAString", 'm', material(R"("type": "diffuse", "texture": 3)"), 3,
     "key 'texture' must be a string, found the number 3"},
    {"TwoSidedOnDielectric", 'm', material(R"("type": "dielectric", "two_sided": true)"), 3,
     "unknown key 'two_sided' in materials.white (expected one of: type, ior, roughness)"},
    {"RoughnessOutOfRange", 'm',
     material(R"("type": "conductor", "eta": 0.2, "k": 3, "roughness": 2)"), 3,
     "key 'roughness' must be in [0, 1], found 2"},
    {"MissingConductorK", 'm', material(R"("type": "conductor", "eta": 0.2)"), 3,
     "missing required key 'k' in materials.white"},
    {"ConductorTableTooShort", 'm',
     material(R"("type": "conductor", "eta": [[400, 0.2], [700, 0.3]], "k": 3)"), 3,
     "key 'eta': 'inline table (line 3)' covers 400-700 nm, but an optical constant must cover 360-830 nm"},
    {"DiffuseKeyOnConductor", 'm',
     material(R"("type": "conductor", "eta": 0.2, "k": 3, "reflectance": 0.5)"), 3,
     "unknown key 'reflectance' in materials.white"},

    // ---- index of refraction
    {"IorNotPositive", 'm', glass("-1.5"), 3, "key 'ior' must be positive, found -1.5"},
    {"IorWrongType", 'm', glass("\"glass\""), 3,
     "key 'ior' must be an index of refraction (a number, or an object with cauchy, sellmeier or table), found a string"},
    {"IorUnknownForm", 'm', glass(R"({"abbe": 50})"), 3,
     "materials.white.ior needs one of the keys: cauchy, sellmeier, table"},
    {"IorTwoForms", 'm', glass(R"({"cauchy": [1.5, 0.004], "table": 1.5})"), 3,
     "keys 'cauchy' and 'table' in materials.white.ior are alternatives"},
    {"CauchyWrongLength", 'm', glass(R"({"cauchy": [1.5]})"), 3,
     "key 'cauchy' must be [A, B] or [A, B, C]"},
    {"CauchyIndexNotPositive", 'm', glass(R"({"cauchy": [-1, 0]})"), 3,
     "key 'cauchy': the Cauchy formula gives n = -1 at 360 nm"},
    {"SellmeierResonanceInTheVisible", 'm',
     glass(R"({"sellmeier": {"B": [1, 0, 0], "C": [0.25, 0, 0]}})"), 3,
     "'materials.white.ior.sellmeier.C[0]' = 0.25 µm² puts a resonance at 500 nm"},
    {"SellmeierMissingC", 'm', glass(R"({"sellmeier": {"B": [1, 0, 0]}})"), 3,
     "missing required key 'C' in materials.white.ior.sellmeier"},
    {"SellmeierNegativeC", 'm', glass(R"({"sellmeier": {"B": [1, 0, 0], "C": [-0.01, 0, 0]}})"), 3,
     "'materials.white.ior.sellmeier.C[0]' must be zero or positive, found -0.01"},
    {"IorTableNotPositive", 'm', glass(R"({"table": [[300, 1.5], [500, 0], [900, 1.5]]})"), 3,
     "key 'table': an index of refraction must be positive"},

    // ---- spectra (as a diffuse reflectance)
    {"ReflectanceAboveOne", 'm', diffuse("1.5"), 3,
     "key 'reflectance': a reflectance cannot exceed 1, but 'constant 1.5' reaches 1.5"},
    {"BuiltInReflectanceAboveOne", 'm', diffuse("\"D65\""), 3,
     "key 'reflectance': a reflectance cannot exceed 1, but 'D65' reaches"},
    {"ScaledReflectanceAboveOne", 'm', diffuse(R"({"spectrum": 0.8, "scale": 2})"), 3,
     "a reflectance cannot exceed 1"},
    {"NegativeConstantSpectrum", 'm', diffuse("-0.1"), 3,
     "key 'reflectance' must be zero or positive, found -0.1"},
    {"RgbReflectanceAboveOne", 'm', diffuse(R"({"rgb": [1.2, 0.5, 0.5]})"), 3,
     "'materials.white.reflectance.rgb[0]' must be in [0, 1], found 1.2"},
    {"RgbWrongLength", 'm', diffuse(R"({"rgb": [0.5, 0.5]})"), 3,
     "key 'rgb' must be an array of 3 numbers, found 2 elements"},
    {"UnknownBuiltInSpectrum", 'm', diffuse("\"FL99\""), 3,
     "key 'reflectance': unknown built-in spectrum 'FL99' (similar: "},
    {"SensorAsASpectrum", 'm', diffuse("\"CIE1931-2\""), 3,
     "key 'reflectance': built-in 'CIE1931-2' (observer) has 3 channels"},
    {"SpectrumWrongType", 'm', diffuse("true"), 3,
     "key 'reflectance' must be a spectrum (a built-in name, a .csv file, a number, [[nm, value], ...] or an object), found true"},
    {"CsvFileMissing", 'm', diffuse("\"paint.csv\""), 3,
     "key 'reflectance': $DIR/paint.csv: no such file"},
    {"CsvFileWithAnError", 'm', diffuse("\"bad.csv\""), 3,
     "key 'reflectance': $DIR/bad.csv:4: column 'value': 'n/a' is not a number"},
    {"CsvFileWithSeveralColumns", 'm', diffuse("\"cmf.csv\""), 3,
     "key 'reflectance': 'cmf.csv' has 3 value columns (x_bar, y_bar, z_bar); choose one"},
    {"CsvColumnNotFound", 'm', diffuse(R"({"file": "cmf.csv", "column": "w_bar"})"), 3,
     "key 'file': $DIR/cmf.csv: no column 'w_bar' (columns: x_bar, y_bar, z_bar)"},
    {"CsvColumnOnANonFileForm", 'm', diffuse(R"({"rgb": [0.5, 0.5, 0.5], "column": "x"})"), 3,
     "unknown key 'column' in materials.white.reflectance (expected one of: file, blackbody, rgb, spectrum)"},
    {"InlineTableWithOneRow", 'm', diffuse("[[500, 0.5]]"), 3,
     "key 'reflectance': an inline spectrum needs at least two rows [nm, value], found 1"},
    {"InlineTableNotIncreasing", 'm',
     material("\"type\": \"diffuse\", \"reflectance\": [\n[400, 0.1],\n[500, 0.2],\n[500, 0.3]]"), 6,
     "'materials.white.reflectance[2]': wavelength 500 nm is not greater than the previous one (500 nm)"},
    {"InlineTableNegativeValue", 'm', diffuse("[[400, 0.1],\n[500, -0.2]]"), 4,
     "'materials.white.reflectance[1]': negative value -0.2"},
    {"InlineTableNegativeWavelength", 'm', diffuse("[[-400, 0.1], [500, 0.2]]"), 3,
     "'materials.white.reflectance[0]': wavelength -400 nm is not positive"},
    {"InlineTableRowWithThreeCells", 'm', diffuse("[[400, 0.1, 3], [500, 0.2]]"), 3,
     "'materials.white.reflectance[0]' must be an array of 2 numbers, found 3 elements"},
    {"SpectrumObjectWithTwoForms", 'm', diffuse(R"({"file": "lamp.csv", "rgb": [0.1, 0.1, 0.1]})"), 3,
     "keys 'file' and 'rgb' in materials.white.reflectance are alternatives"},
    {"SpectrumObjectWithNoForm", 'm', diffuse(R"({"colour": 3})"), 3,
     "materials.white.reflectance needs one of the keys: file, blackbody, rgb, spectrum"},
    {"ScaleWithoutSpectrum", 'm', diffuse(R"({"rgb": [0.5, 0.5, 0.5], "scale": 0.5})"), 3,
     "unknown key 'scale' in materials.white.reflectance"},
    {"NegativeScale", 'm', diffuse(R"({"spectrum": 0.5, "scale": -1})"), 3,
     "key 'scale' must be zero or positive, found -1"},
    {"SpectrumWithoutScale", 'm', diffuse(R"({"spectrum": 0.5})"), 3,
     "missing required key 'scale' in materials.white.reflectance"},

    // ---- shapes
    {"UnknownShapeType", 's', R"({"type": "cone", "material": "white"})", 4,
     "key 'type' must be one of: mesh, rectangle, box, disk, sphere (found 'cone')"},
    {"MissingShapeType", 's', R"({"material": "white"})", 4, "missing required key 'type' in shapes[0]"},
    {"ShapeNotAnObject", 's', "\"sphere\"", 4, "'shapes[0]' must be an object, found a string"},
    {"UnknownMaterialName", 's', R"({"type": "sphere", "material": "whte"})", 4,
     "unknown material 'whte' (did you mean 'white'?); defined: white"},
    {"ShapeWithoutMaterialOrEmission", 's', R"({"type": "sphere"})", 4,
     "shapes[0] has no \"material\""},
    {"MeshFileMissing", 's', R"({"type": "mesh", "file": "dragon.obj", "material": "white"})", 4,
     "key 'file': mesh file 'dragon.obj' not found (looked for $DIR/dragon.obj)"},
    {"MeshNotObj", 's', R"({"type": "mesh", "file": "mesh.ply", "material": "white"})", 4,
     "key 'file': 'mesh.ply' is not an OBJ file (.obj)"},
    {"MeshWithoutFile", 's', R"({"type": "mesh", "material": "white"})", 4,
     "missing required key 'file' in shapes[0]"},
    {"RadiusNotPositive", 's', sphereWith(R"("radius": -1)"), 4, "key 'radius' must be positive, found -1"},
    {"RectangleWidthZero", 's', R"({"type": "rectangle", "width": 0, "material": "white"})", 4,
     "key 'width' must be positive, found 0"},
    {"BoxSizeZero", 's', R"({"type": "box", "size": [1, 0, 1], "material": "white"})", 4,
     "'shapes[0].size[1]' must be positive, found 0"},
    {"RadiusOnABox", 's', R"({"type": "box", "radius": 1, "material": "white"})", 4,
     "unknown key 'radius' in shapes[0] (expected one of: type, size, material"},
    {"UnknownShapeKey", 's', sphereWith(R"("colour": 2)"), 4, "unknown key 'colour' in shapes[0]"},
    {"SecondShapeError", 's', kShapes + ",\n" + R"({"type": "disk", "radius": 0, "material": "white"})", 5,
     "key 'radius' must be positive, found 0"},
    {"FlipNormalsNotABool", 's', sphereWith(R"("flip_normals": 1)"), 4,
     "key 'flip_normals' must be true or false, found the number 1"},

    // ---- transforms
    {"ScaleZero", 's', sphereWith(R"("transform": {"scale": 0})"), 4,
     "key 'scale' must not be zero (the transform would be singular)"},
    {"ScaleComponentZero", 's', sphereWith(R"("transform": {"scale": [1, 0, 1]})"), 4,
     "key 'scale' must not be zero"},
    {"MatrixWrongCount", 's', sphereWith(R"("transform": {"matrix": [1, 0, 0, 1]})"), 4,
     "key 'matrix' must be an array of 16 numbers, found 4 elements"},
    {"MatrixNotAffine", 's',
     sphereWith(R"("transform": {"matrix": [1, 0, 0, 0,  0, 1, 0, 0,  0, 0, 1, 0,  0, 0, 1, 0]})"), 4,
     "key 'matrix' must be affine: its last row (elements 12-15) must be 0, 0, 0, 1"},
    {"MatrixWithTranslate", 's',
     sphereWith(R"("transform": {"matrix": )" + kIdentity + R"(, "translate": [1, 0, 0]})"), 4,
     "key 'translate' cannot be combined with 'matrix'"},
    {"SingularMatrix", 's',
     sphereWith(R"("transform": {"matrix": [1, 0, 0, 0,  2, 0, 0, 0,  0, 0, 1, 0,  0, 0, 0, 1]})"), 4,
     "key 'transform' is singular"},
    {"RotateAxisZero", 's', sphereWith(R"("transform": {"rotate": {"axis": [0, 0, 0], "angle": 30}})"), 4,
     "key 'axis' must not be zero"},
    {"RotateWithoutAngle", 's', sphereWith(R"("transform": {"rotate": {"axis": [0, 1, 0]}})"), 4,
     "missing required key 'angle' in shapes[0].transform.rotate"},
    {"TransformElementNotAnObject", 's', sphereWith(R"("transform": [{"scale": 2}, 5])"), 4,
     "'shapes[0].transform[1]' must be a transform object (translate, rotate, scale or matrix), found the number 5"},
    {"UnknownTransformKey", 's', sphereWith(R"("transform": {"translation": [1, 0, 0]})"), 4,
     "unknown key 'translation' in shapes[0].transform"},

    // ---- emission
    {"TwoEmissionAmounts", 'l', pointEmission(R"({"spectrum": "D65", "flux_lm": 100, "scale": 2})"), 5,
     "keys 'flux_lm' and 'scale' in lights[0].emission are alternatives"},
    {"NoEmissionAmount", 'l', pointEmission(R"({"spectrum": "D65"})"), 5,
     "lights[0].emission needs one of the keys: flux_lm, luminance, intensity_cd, scale"},
    {"LuminanceOnAPointLight", 'l', pointEmission(R"({"spectrum": "D65", "luminance": 100})"), 5,
     "key 'luminance' (cd/m²) is for area lights"},
    {"IntensityOnAnAreaLight", 's', R"({"type": "disk", "emission": {"spectrum": "D65", "intensity_cd": 100}})", 4,
     "key 'intensity_cd' is for point and spot lights"},
    {"EmissionAmountNotPositive", 'l', pointEmission(R"({"spectrum": "D65", "flux_lm": 0})"), 5,
     "key 'flux_lm' must be positive, found 0"},
    {"NoLuminousContent", 'l', pointEmission(R"({"spectrum": [[900, 1], [1000, 1]], "flux_lm": 100})"), 5,
     "has no luminous content"},
    {"EmissionSpectrumZero", 'l', pointEmission(R"({"spectrum": 0, "scale": 1})"), 5,
     "key 'spectrum': 'constant 0' is zero everywhere; a light must emit"},
    {"TwoSidedOnAPointLight", 'l', pointEmission(R"({"spectrum": "D65", "scale": 1, "two_sided": true})"), 5,
     "key 'two_sided' is for area lights"},
    {"EmissionWithoutSpectrum", 'l', pointEmission(R"({"flux_lm": 100})"), 5,
     "missing required key 'spectrum' in lights[0].emission"},
    {"EmissionNotAnObject", 'l', pointEmission("\"D65\""), 5,
     "key 'emission' must be an emission object"},
    {"BlackbodyNotPositive", 'l', pointEmission(R"({"spectrum": {"blackbody": -5}, "flux_lm": 100})"), 5,
     "key 'blackbody' must be positive, found -5"},
    {"UnknownEmissionKey", 's', R"({"type": "disk", "emission": {"spectrum": "D65", "luminance": 10, "colour": 1}})", 4,
     "unknown key 'colour' in shapes[0].emission"},

    // ---- lights
    {"UnknownLightType", 'l', R"({"type": "area", "position": [0, 1, 0]})", 5,
     "key 'type' must be one of: point, spot (found 'area')"},
    {"PointLightWithoutPosition", 'l', R"({"type": "point", "emission": {"spectrum": "D65", "flux_lm": 1}})", 5,
     "missing required key 'position' in lights[0]"},
    {"PointLightWithoutEmission", 'l', R"({"type": "point", "position": [0, 1, 0]})", 5,
     "missing required key 'emission' in lights[0]"},
    {"SpotWithLookAtAndDirection", 'l', spot(R"("look_at": [0, 0, 0], "direction": [0, -1, 0])"), 5,
     "keys 'look_at' and 'direction' in lights[0] are alternatives"},
    {"SpotWithoutAim", 'l', spot(R"("cone_angle": 30)"), 5,
     "lights[0] needs one of the keys: look_at, direction"},
    {"SpotDirectionZero", 'l', spot(R"("direction": [0, 0, 0])"), 5, "key 'direction' must not be zero"},
    {"SpotLooksAtItself", 'l', spot(R"("look_at": [0, 4, 0])"), 5, "the spot light looks at its own position"},
    {"SpotConeOutOfRange", 'l', spot(R"("direction": [0, -1, 0], "cone_angle": 180)"), 5,
     "key 'cone_angle' must be in (0, 180), found 180"},
    {"SpotFalloffBeyondCone", 'l', spot(R"("direction": [0, -1, 0], "cone_angle": 20, "falloff_start": 25)"), 5,
     "key 'falloff_start' must be in [0, 20], found 25"},
    {"UnknownLightKey", 'l', spot(R"("direction": [0, -1, 0], "radius": 1)"), 5,
     "unknown key 'radius' in lights[0]"},
};

void PrintTo(const ErrorCase& c, std::ostream* os) { *os << c.name; }

class SceneError : public ::testing::TestWithParam<ErrorCase> {};

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

TEST_P(SceneError, FailsWithOneLineNamingFileLineAndCause) {
  const ErrorCase& c = GetParam();
  testing_support::TempFolder dir;
  dir.write("lamp.csv", "wavelength_nm,value\n400,1\n700,1\n");
  dir.write("bad.csv", "# a broken file\nwavelength_nm,value\n400,0.5\n500,n/a\n");
  dir.write("cmf.csv", "wavelength_nm,x_bar,y_bar,z_bar\n400,1,2,3\n700,1,2,3\n");
  dir.write("bunny.obj", "v 0 0 0\n");
  dir.write("mesh.ply", "ply\n");
  std::filesystem::path scene = dir.write("scene.json", sceneText(c));
  std::string fragment = replaceAll(c.fragment, "$DIR", dir.path().string());
  try {
    parseSceneFile(scene, test::builtinCatalog());
    FAIL() << "no error for:\n" << sceneText(c);
  } catch (const InputError& e) {
    std::string what = e.what();
    std::string prefix = scene.string() + (c.line > 0 ? ":" + std::to_string(c.line) : "") + ": ";
    EXPECT_EQ(what.rfind(prefix, 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what << "\nexpected: " << fragment;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    EXPECT_EQ(e.file(), scene.string());
    EXPECT_EQ(e.line(), c.line);
  }
}

INSTANTIATE_TEST_SUITE_P(Scene, SceneError, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<ErrorCase>& param) {
                           return std::string(param.param.name);
                         });

TEST(SceneErrorFile, MissingSceneFileIsNamed) {
  try {
    parseSceneFile("/nonexistent/folder/scene.json", test::builtinCatalog());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/folder/scene.json: no such file");
  }
}

}  // namespace
}  // namespace phosphor

// parseSwp on broken models: each error at the right line and column, with
// a message that says what was expected and what was found.
#include <gtest/gtest.h>

#include "swp_test_helpers.h"

namespace swept::test {
namespace {

/// One broken model and its first error. `message` is the whole message
/// unless `part` is set, then a part of it (for messages whose wording is
/// expected to change; see the notes beside them).
struct BrokenModel {
    const char* what;
    const char* text;
    int line;
    int column;
    const char* message;
    bool part = false;
    std::size_t errors = 1;  ///< how many errors the whole model has
};

// Columns count bytes from 1. A "P4" in a comment is "[0 0] [1 0] [1 1] [0 1]".
const BrokenModel kBrokenModels[] = {
    // --- control point counts ------------------------------------------------
    {"bez2 with 5 points", "bez2 a 4 5\n[0 0] [1 0] [1 1] [0 1] [0 2]", 1, 10,
     "bez2 'a' has 5 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): remove 1 or add 2"},
    {"bez2 with 6 points", "bez2 a 4 6\n[0 0] [1 0] [1 1] [0 1] [0 2] [0 3]", 1, 10,
     "bez2 'a' has 6 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): remove 2 or add 1"},
    {"bez2 with 3 points", "bez2 a 4 3\n[0 0] [1 0] [1 1]", 1, 10,
     "bez2 'a' has 3 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): add 1"},
    {"bez3 with 8 points", "bez3 a 4 8\n[0 0 0] [1 0 0] [1 1 0] [0 1 0]\n[0 0 1] [1 0 1] [1 1 1] [0 1 1]", 1, 10,
     "bez3 'a' has 8 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): remove 1 or add 2"},
    {"bez3 with no points", "bez3 a 4 0", 1, 10,
     "bez3 'a' has 0 control points; a piecewise cubic Bezier needs 3k+1 (4, 7, 10, ...): add 4"},
    {"bsp2 with 3 points", "bsp2 a 4 3\n[0 0] [1 0] [1 1]", 1, 10,
     "bsp2 'a' has 3 control points; a cubic B-spline needs at least 4"},
    {"bsp3 with 1 point", "bsp3 a 4 1 [0 0 0]", 1, 10,
     "bsp3 'a' has 1 control point; a cubic B-spline needs at least 4"},

    // --- commas ---------------------------------------------------------------
    {"comma between x and y", "bez2 a 4 4\n[1,0] [1 0] [1 1] [0 1]", 2, 3,
     "expected y coordinate of control point 1 of 4 of bez2 'a', found ',0]' (numbers are separated by blanks, not "
     "commas)"},
    {"comma between y and z", "bez3 a 4 4\n[1 0,0] [1 0 0] [1 1 0] [0 1 0]", 2, 5,
     "expected z coordinate of control point 1 of 4 of bez3 'a', found ',0]' (numbers are separated by blanks, not "
     "commas)"},
    {"comma as the closer", "bez2 a 4 4\n[1 0,] [1 0] [1 1] [0 1]", 2, 5,
     "expected the closing delimiter of control point 1 of 4 of bez2 'a', found ',' (numbers are separated by blanks, "
     "not commas)"},

    // --- unknown keywords -------------------------------------------------------
    {"bez4", "bez4 a 4 4", 1, 1,
     "unknown object type 'bez4'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg "
     "(did you mean 'bez2'?)"},
    {"circle", "circle c 4 1", 1, 1,
     "unknown object type 'circle'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg "
     "(did you mean 'circ'?)"},
    {"srve after a good object", "circ c 4 1\nsrve s 4 c", 2, 1,
     "unknown object type 'srve'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg "
     "(did you mean 'srev'?)"},
    {"a word far from any keyword", "surface s 4 c", 1, 1,
     "unknown object type 'surface'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg"},

    // --- names ------------------------------------------------------------------
    {"duplicate curve", "circ c 4 1\ncirc c 4 2", 2, 6, "name 'c' is already used by the circ at 1:6"},
    {"surface named like a curve", "circ c 4 1\nsrev c 4 c", 2, 6, "name 'c' is already used by the circ at 1:6"},
    {"curve named like a surface", "circ c 4 1\nsrev s 4 c\nbez2 s 4 4 [0 0] [1 0] [1 1] [0 1]", 3, 6,
     "name 's' is already used by the srev at 2:6"},
    {"name missing", "bez2 4 4 [0 0] [1 0] [1 1] [0 1]", 1, 10,
     "expected the number of control points of bez2 '4' (a whole number), found '[0' (is the name missing? '4' stands "
     "where the name goes)"},

    // --- references ---------------------------------------------------------------
    {"undefined profile", "srev s 4 nosuch", 1, 10, "the profile of srev 's' refers to 'nosuch', which is not defined"},
    {"undefined sweep", "circ c 4 1\ngcyl g c nosuch", 2, 10,
     "the sweep of gcyl 'g' refers to 'nosuch', which is not defined"},
    {"misspelt profile", "circ prof 4 1\nsrev s 4 porf", 2, 10,
     "the profile of srev 's' refers to 'porf', which is not defined (did you mean 'prof'?)"},
    {"names are case-sensitive", "circ c 4 1\nsrev s 4 C", 2, 10,
     "the profile of srev 's' refers to 'C', which is not defined (did you mean 'c'?)"},
    {"forward reference (profile)", "srev s 4 c\ncirc c 4 1", 1, 10,
     "the profile of srev 's' refers to 'c', which is defined only later, at 2:6; curves must be defined before the "
     "surfaces that use them"},
    {"forward reference (sweep)", "circ p 4 1\ngcyl g p w\nbez3 w 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]", 2, 10,
     "the sweep of gcyl 'g' refers to 'w', which is defined only later, at 3:6; curves must be defined before the "
     "surfaces that use them"},
    {"profile is a surface", "circ c 4 1\nsrev s 4 c\ngcyl g s c", 3, 8,
     "the profile of gcyl 'g' refers to 's', the srev at 2:6, which is a surface, not a curve"},
    {"sweep is a surface", "circ c 4 1\ncirc p 4 1\ngcyl g p c\ngcyl h p g", 4, 10,
     "the sweep of gcyl 'h' refers to 'g', the gcyl at 3:6, which is a surface, not a curve"},
    {"profile is '.'", "circ . 4 1\nsrev s 4 .", 2, 10,
     "the profile of srev 's' is '.', which is anonymous and cannot be referred to; give the curve a name"},
    {"sweep is '.'", "circ c 4 1\nbez3 . 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 1]\ngcyl g c .", 3, 10,
     "the sweep of gcyl 'g' is '.', which is anonymous and cannot be referred to; give the curve a name"},
    {"3D profile of srev", "bez3 a 4 4 [0 0 0] [1 0 1] [1 1 0] [0 1 0]\nsrev s 4 a", 2, 10,
     "the profile of srev 's' must be a 2D curve (bez2, bsp2, circ, bezier2, bspline2, nurbs2, hermite2, catmull2, "
     "interp2 or conic2), but 'a' at 1:6 is a bez3"},
    {"flat 3D profile of gcyl", "bsp3 a 4 4 [0 0 0] [1 0 0] [1 1 0] [0 1 0]\ngcyl g a a", 2, 8,
     "the profile of gcyl 'g' must be a 2D curve (bez2, bsp2, circ, bezier2, bspline2, nurbs2, hermite2, catmull2, "
     "interp2 or conic2), but 'a' at 1:6 is a bsp3 (all its z are 0: "
     "write it as a bsp2)"},

    // --- coordinates --------------------------------------------------------------
    {"one coordinate in a 2D point", "bez2 a 4 4\n[1] [1 0] [1 1] [0 1]", 2, 3,
     "expected y coordinate of control point 1 of 4 of bez2 'a', found ']' (a bez2 point has 2 coordinates)"},
    {"empty point", "bez3 a 4 4\n[] [1 0 0] [1 1 0] [0 1 0]", 2, 2,
     "expected x coordinate of control point 1 of 4 of bez3 'a', found ']'"},
    {"three coordinates in a 2D point", "bez2 a 4 4\n[1 2 3] [1 0] [1 1] [0 1]", 2, 6,
     "expected the closing delimiter of control point 1 of 4 of bez2 'a' after its 2 coordinates, found '3]' (a bez2 "
     "point has 2 coordinates)"},
    {"two coordinates in a 3D point", "bez3 a 4 4\n[1 2] [1 0 0] [1 1 0] [0 1 0]", 2, 5,
     "expected z coordinate of control point 1 of 4 of bez3 'a', found ']' (a bez3 point has 3 coordinates)"},
    {"letters for numbers", "bez2 a 4 4\n[a b] [1 0] [1 1] [0 1]", 2, 2,
     "expected x coordinate of control point 1 of 4 of bez2 'a', found 'a'"},
    {"x out of range", "bez2 a 4 4\n[1e999 0] [1 0] [1 1] [0 1]", 2, 2,
     "number '1e999' is out of range (x coordinate of control point 1 of 4 of bez2 'a'): swept takes 0 or a magnitude "
     "from 1e-30 to 1e30 (docs/swp-format.md, Numbers swept accepts)"},
    {"radius out of range", "circ c 4 -1e999", 1, 10,
     "number '-1e999' is out of range (the radius of circ 'c'): swept takes 0 or a magnitude from 1e-30 to 1e30 "
     "(docs/swp-format.md, Numbers swept accepts)"},
    {"inf", "bez2 a 4 4\n[inf 0] [1 0] [1 1] [0 1]", 2, 2,
     "expected x coordinate of control point 1 of 4 of bez2 'a', found 'inf'"},
    {"nan radius", "circ c 4 nan", 1, 10, "expected the radius of circ 'c', found 'nan'"},

    // --- STEPS ----------------------------------------------------------------------
    {"negative STEPS", "bez2 a -4 4", 1, 8, "STEPS of bez2 'a' must be at least 1, found '-4'"},
    {"zero STEPS", "circ c 0 1", 1, 8, "STEPS of circ 'c' must be at least 1, found '0'"},
    {"fractional STEPS", "circ c 4 1\nsrev s 2.5 c", 2, 8, "STEPS of srev 's' must be a whole number, found '2.5'"},
    {"STEPS with an exponent", "bez2 a 1e3 4", 1, 8, "STEPS of bez2 'a' must be a whole number, found '1e3'"},
    {"huge STEPS", "bsp2 a 99999999999 4", 1, 8, "STEPS of bsp2 'a' is too large: '99999999999' (at most 2147483647)"},
    {"STEPS one too many", "circ c 2147483648 1", 1, 8,
     "STEPS of circ 'c' is too large: '2147483648' (at most 2147483647)"},
    {"STEPS not a number", "bez2 a x 4", 1, 8, "expected STEPS of bez2 'a' (a whole number), found 'x'"},

    // --- COUNT ----------------------------------------------------------------------
    {"COUNT missing", "bez2 a 4\n[0 0] [1 0] [1 1] [0 1]", 2, 1,
     "expected the number of control points of bez2 'a' (a whole number), found '[0'"},
    {"negative COUNT", "bsp2 a 4 -4", 1, 10,
     "the number of control points of bsp2 'a' must not be negative, found '-4'"},
    {"fractional COUNT", "bez2 a 4 4.0 [0 0] [1 0] [1 1] [0 1]", 1, 10,
     "the number of control points of bez2 'a' must be a whole number, found '4.0'"},
    {"huge COUNT", "bez2 a 4 4294967296", 1, 10,
     "the number of control points of bez2 'a' is too large: '4294967296' (at most 4294967295)"},

    // --- end of file ------------------------------------------------------------------
    {"end after the keyword", "bez2", 1, 5, "unexpected end of file: expected a name after 'bez2'"},
    {"end after the keyword and a CRLF", "circ\r\n", 2, 1, "unexpected end of file: expected a name after 'circ'"},
    {"end after the name", "bez2 a", 1, 7, "unexpected end of file: expected STEPS of bez2 'a'"},
    {"end after STEPS", "bez2 a 4", 1, 9, "unexpected end of file: expected the number of control points of bez2 'a'"},
    {"end after the opener", "bez2 a 4 4\n[", 2, 2,
     "unexpected end of file: expected x coordinate of control point 1 of 4 of bez2 'a'"},
    {"end inside a point", "bez2 a 4 4\n[0", 2, 3,
     "unexpected end of file: expected y coordinate of control point 1 of 4 of bez2 'a'"},
    {"end before the closer", "bez2 a 4 4\n[0 0", 2, 5,
     "unexpected end of file: expected the closing delimiter of control point 1 of 4 of bez2 'a'"},
    {"end between points", "bez2 a 4 4\n[0 0] [1 0]\n", 3, 1,
     "unexpected end of file: expected control point 3 of 4 of bez2 'a' (4 control points declared, 2 given)"},
    {"end before the radius", "circ c 4", 1, 9, "unexpected end of file: expected the radius of circ 'c'"},
    {"end before the srev profile", "srev s 4", 1, 9, "unexpected end of file: expected the profile curve of srev 's'"},
    {"end before the gcyl profile", "gcyl g", 1, 7, "unexpected end of file: expected the profile curve of gcyl 'g'"},
    {"end before the gcyl sweep", "gcyl g p", 1, 9, "unexpected end of file: expected the sweep curve of gcyl 'g'"},

    // --- fewer points than COUNT before the next keyword -----------------------------
    {"next keyword where a point goes", "bez2 a 4 4 [0 0] [1 0]\nsrev s 4 a", 2, 1,
     "bez2 'a' declares 4 control points but only 2 come before 'srev'"},
    {"next keyword in capitals", "bsp3 a 4 5 [0 0 0] [1 0 0] [1 1 0] [0 1 0]\nCIRC c 4 1", 2, 1,
     "bsp3 'a' declares 5 control points but only 4 come before 'CIRC'"},
    {"next keyword where a number goes", "bez2 a 4 4 [0 0] [1 0] [1 1] [0\nsrev s 4 a", 2, 1,
     "expected y coordinate of control point 4 of 4 of bez2 'a', found 'srev' (a number is missing before the next "
     "object)"},
    {"next keyword where the closer goes", "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1\nsrev s 4 a", 2, 1,
     "control point 4 of 4 of bez2 'a' has no closing delimiter before 'srev'"},

    // --- options --------------------------------------------------------------------------
    {"unknown option", "circ c 4 1 foo=1", 1, 12,
     "unknown option 'foo' for circ 'c'; it takes frames=, up=, center= or tolerance="},
    {"bad frames=", "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1] frames=bad", 1, 43,
     "frames= of bez2 'a' must be rmf, mit or frenet, found 'bad'"},
    {"empty frames=", "circ c 4 1 frames=", 1, 19, "frames= of circ 'c' must be rmf, mit or frenet, found ''"},
    {"bad axis=", "circ c 4 1\nsrev s 4 c axis=w", 2, 17, "axis= of srev 's' must be x, y or z, found 'w'"},
    {"axis= with two axes", "circ c 4 1\nsrev s 4 c axis=xy", 2, 17, "axis= of srev 's' must be x, y or z, found 'xy'"},
    {"up= with two numbers", "circ c 4 1 up=1,2", 1, 15,
     "up= of circ 'c' must be three numbers separated by commas, like up=0,1,0; found '1,2'"},
    {"up= with four numbers", "circ c 4 1\ngcyl g c c up=1,2,3,4", 2, 15,
     "up= of gcyl 'g' must be three numbers separated by commas, like up=0,1,0; found '1,2,3,4'"},
    {"up= zero", "circ c 4 1 up=0,0,0", 1, 15, "up= of circ 'c' must not be the zero vector"},
    // The value is three numbers; the message should say that 1e999 is out of range.
    {"up= out of range", "circ c 4 1 up=1e999,0,0", 1, 15,
     "up= of circ 'c' must be three numbers separated by commas, like up=0,1,0; number '1e999' is out of range: swept "
     "takes 0 or a magnitude from 1e-30 to 1e30 (docs/swp-format.md, Numbers swept accepts)"},
    {"center= with one number", "circ c 4 1 center=1", 1, 19,
     "center= of circ 'c' must be two numbers separated by commas, like center=-2,0; found '1'"},
    {"center= with letters", "circ c 4 1 center=a,b", 1, 19,
     "center= of circ 'c' must be two numbers separated by commas, like center=-2,0; found 'a,b'"},
    // Could add where the first one is: "(first at 1:12)".
    {"option twice", "circ c 4 1 frames=rmf frames=mit", 1, 23,
     "option frames= is given twice for circ 'c' (first at 1:12)"},
    {"option twice, other case", "circ c 4 1 up=0,1,0 UP=1,0,0", 1, 21,
     "option up= is given twice for circ 'c' (first at 1:12)"},
    // 'axis' is not unknown: it belongs to srev. Better: "axis= applies only to srev; circ 'c' takes ...".
    {"axis= on a circ", "circ c 4 1 axis=x", 1, 12,
     "axis= applies only to srev; circ 'c' takes frames=, up=, center= or tolerance="},
    {"center= on a bez2", "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1] center=1,1", 1, 36,
     "center= applies only to circ; bez2 'a' takes frames=, up= or tolerance="},
    {"frames= on a srev", "circ c 4 1\nsrev s 4 c frames=rmf", 2, 12,
     "frames= applies only to curves and gcyl; srev 's' takes axis=, tolerance=, uv=, caps=, angle=, turns= or pitch="},
    {"axis= on a gcyl", "circ c 4 1\ngcyl g c c axis=y", 2, 12,
     "axis= applies only to srev; gcyl 'g' takes frames=, up=, tolerance=, uv=, caps=, scale=, twist=, twist_rate=, "
     "along= or holes="},

    // --- partial revolutions, screws, scale and twist -------------------------------------------
    {"axis= of the zero vector", "circ c 4 1\nsrev s 4 c axis=0,0,0", 2, 17,
     "axis= of srev 's' must not be the zero vector"},
    {"axis= of two numbers", "circ c 4 1\nsrev s 4 c axis=1,2", 2, 17,
     "axis= of srev 's' must be x, y, z or a direction of three numbers, like axis=1,1,0; found '1,2'"},
    {"angle= of 0", "circ c 4 1\nsrev s 4 c angle=0", 2, 18,
     "angle= of srev 's' must be one number of degrees, not 0, at most 360 either way (for more, use turns=), found "
     "'0'"},
    {"angle= past a turn", "circ c 4 1\nsrev s 4 c angle=400", 2, 18,
     "angle= of srev 's' must be one number of degrees, not 0, at most 360 either way (for more, use turns=), found "
     "'400'"},
    {"angle= and turns=", "circ c 4 1\nsrev s 4 c angle=90 turns=0.5", 2, 27,
     "srev 's' has both angle= and turns=; give one (angle=90 is turns=0.25)"},
    {"turns= past one without pitch=", "circ c 4 1 center=2,0\nsrev s 4 c turns=2", 2, 18,
     "srev 's' turns 2 times without pitch=, over itself; a revolution turns at most once, or give pitch= (the "
     "rise per turn) for a screw"},
    {"pitch= with letters", "circ c 4 1\nsrev s 4 c turns=2 pitch=up", 2, 26,
     "pitch= of srev 's' must be one number (the rise per turn); found 'up'"},
    {"scale= of 0", "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g c p scale=1,0", 3, 18,
     "scale= of gcyl 'g' must be a positive number, positive numbers separated by commas, or the name of a 2D "
     "curve, found '1,0'"},
    {"scale= names no curve", "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g c p scale=taper", 3, 18,
     "the scale curve of gcyl 'g' refers to 'taper', which is not defined"},
    {"scale= curve that is no graph",
     "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\nbez2 Taper 4 4 [0 1] [1 2] [0.5 1] [2 1]\n"
     "gcyl g c p scale=Taper",
     4, 18,
     "the scale curve of gcyl 'g', bez2 'Taper', must be a graph: its points' x must strictly increase or "
     "decrease, so that its y is the scale at each fraction of the sweep"},
    {"twist= and twist_rate=",
     "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g c p twist=90 twist_rate=10", 3, 32,
     "gcyl 'g' has both twist= (over the whole sweep) and twist_rate= (per unit of length); give one"},
    {"twist= of two numbers", "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g c p twist=1,2", 3, 18,
     "twist= of gcyl 'g' must be one number (degrees over the whole sweep), found '1,2'"},
    {"along= of something else", "circ c 4 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g c p along=time", 3, 18,
     "along= of gcyl 'g' must be length or parameter, found 'time'"},
    {"caps=yes on an open profile",
     "bez2 arc 4 4 [1 0] [1 1] [0 1] [-1 1]\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g arc p caps=yes", 3, 19,
     "caps=yes of gcyl 'g' needs a closed profile, but bez2 'arc' ends away from where it starts; close it or drop "
     "caps="},
    {"caps=yes on an open profile of a srev", "bez2 arc 4 4 [1 0] [2 1] [1 2] [1 3]\nsrev s 8 arc angle=90 caps=yes", 2,
     28,
     "caps=yes of srev 's' needs a closed profile, but bez2 'arc' ends away from where it starts; close it or drop "
     "caps="},
    {"holes= of an open curve",
     "circ o 8 1\nbez2 arc 4 4 [0 0] [0.2 0.2] [0.3 0] [0.4 0.2]\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\n"
     "gcyl g o p holes=arc",
     4, 18, "the hole bez2 'arc' of gcyl 'g' ends away from where it starts; a hole must be a closed curve"},
    {"holes= naming no curve",
     "circ o 8 1\ncirc i 8 0.5\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g o p holes=i,j", 4, 20,
     "the hole of gcyl 'g' refers to 'j', which is not defined (did you mean 'i'?)"},
    {"holes= with an empty name", "circ o 8 1\nbez3 p 4 4 [0 0 0] [0 0 1] [0 0 2] [0 0 3]\ngcyl g o p holes=a,,b", 3,
     18, "holes= of gcyl 'g' must be names of closed 2D curves separated by commas, found 'a,,b'"},

    // --- patches, surfaces, BPT files and lofts ------------------------------------------------
    {"patch with a count that is no multiple", "patch p 4 1 1 5 [0 0 0] [1 0 0] [0 1 0] [1 1 0] [2 2 0]", 1, 15,
     "patch 'p' has 5 control points; a patch of degrees 1 x 1 has 4, so give a multiple of 4 (4 for one patch, 8 "
     "for two, ...)"},
    {"patch of degree 0", "patch p 4 0 1 4 [0 0 0] [1 0 0] [0 1 0] [1 1 0]", 1, 11,
     "the DEGREE in u of patch 'p' must be at least 1, found '0'"},
    {"patch with 2D points", "patch p 4 1 1 4 [0 0] [1 0] [0 1] [1 1]", 1, 21,
     "expected z coordinate of control point 1 of 4 of patch 'p', found ']' (a patch point has 3 coordinates)"},
    {"patch with a weight too few", "patch p 4 1 1 4 [0 0 0] [1 0 0] [0 1 0] [1 1 0] weights=1,2,1", 1, 57,
     "patch 'p' has 3 weights for 4 control points; give one weight per point"},
    {"nsurf too few points in v", "nsurf s 4 2 2 3 2 [0 0 0] [0 1 0] [1 0 0] [1 1 0] [2 0 0] [2 1 0]", 1, 17,
     "nsurf 's' has 2 control points in v; degree 2 needs at least 3"},
    {"nsurf knots_u of the wrong count", "nsurf s 4 1 1 2 2 [0 0 0] [0 1 0] [1 0 0] [1 1 0] knots_u=0,0,1,1,1", 1, 59,
     "nsurf 's' (in u) has 5 knots; degree 1 with 2 control points needs 4 (points + degree + 1)"},
    {"nsurf knots_v decreasing", "nsurf s 4 1 1 2 2 [0 0 0] [0 1 0] [1 0 0] [1 1 0] knots_v=0,1,0.5,1", 1, 59,
     "knot 3 of nsurf 's' (in v) is smaller than knot 2: knots must not decrease"},
    {"nsurf knots_u of letters", "nsurf s 4 1 1 2 2 [0 0 0] [0 1 0] [1 0 0] [1 1 0] knots_u=closed", 1, 59,
     "knots_u= of nsurf 's' must be clamped, uniform or a list of numbers separated by commas; found 'closed'"},
    {"bpt without a file", "bpt t 4", 1, 8, "unexpected end of file: expected the BPT file of bpt 't'"},
    {"loft of one section", "circ a 8 1\nloft l 4 3 1 a", 2, 12,
     "loft 'l' has 1 section; a loft goes through at least 2 section curves"},
    {"loft with a section missing", "circ a 8 1\nloft l 4 3 3 a a", 2, 17,
     "unexpected end of file: expected section 3 of 3 of loft 'l'"},
    {"loft of an undefined section", "circ a 8 1\nloft l 4 3 2 a b", 2, 16,
     "the section of loft 'l' refers to 'b', which is not defined (did you mean 'a'?)"},
    {"loft through a surface", "circ a 8 1\nsrev s 8 a\nloft l 4 3 2 a s", 3, 16,
     "the section of loft 'l' refers to 's', the srev at 2:6, which is a surface, not a curve"},

    // --- swept's curve kinds -----------------------------------------------------------------
    {"bezier2 of degree 2 with 4 points", "bezier2 a 8 2 4 [0 0] [1 0] [1 1] [0 1]", 1, 15,
     "bezier2 'a' has 4 control points; a piecewise Bezier of degree 2 needs 2k+1 (3, 5, 7, ...)"},
    {"bezier3 of degree 0", "bezier3 a 8 0 2 [0 0 0] [1 0 0]", 1, 13,
     "the DEGREE of bezier3 'a' must be at least 1, found '0'"},
    {"bspline2 of degree 16", "bspline2 a 8 16 2 [0 0] [1 0]", 1, 14,
     "the DEGREE of bspline2 'a' is too large: '16' (at most 15)"},
    {"bspline2 with too few points", "bspline2 a 8 3 3 [0 0] [1 0] [1 1]", 1, 16,
     "bspline2 'a' has 3 control points; a B-spline of degree 3 needs at least 4"},
    {"bspline2 point with 3 numbers", "bspline2 a 8 1 2 [0 0 0] [1 0]", 1, 23,
     "expected the closing delimiter of control point 1 of 2 of bspline2 'a' after its 2 coordinates, found '0]' (a "
     "bspline2 point has 2 coordinates)"},
    {"knots= too short", "bspline2 a 8 1 2 [0 0] [1 0] knots=0,1,2", 1, 36,
     "bspline2 'a' has 3 knots; degree 1 with 2 control points needs 4 (points + degree + 1)"},
    {"knots= decreasing", "bspline2 a 8 1 2 [0 0] [1 0] knots=0,1,0.5,2", 1, 36,
     "knot 3 of bspline2 'a' is smaller than knot 2: knots must not decrease"},
    {"knots= repeated too often", "bspline2 a 8 1 3 [0 0] [1 0] [2 0] knots=0,0,0,1,1", 1, 42,
     "knot value 0 of bspline2 'a' is repeated 3 times; degree 1 allows at most 2"},
    {"knots= with an empty domain", "bspline2 a 8 1 2 [0 0] [1 0] knots=0,1,1,2", 1, 36,
     "bspline2 'a' has an empty domain: knots 2 and 3 are equal"},
    {"knots= with a domain shorter than the knot tolerance", "bspline2 c 4 1 2 [0 0] [1 1] knots=0,1,1.0000000000001,2",
     1, 36,
     "bspline2 'c' has an empty domain: knots 2 and 3 are equal (knots 2 to 3 differ by less than 1e-12 of the knot "
     "range, so they count as one)"},
    {"name used twice", "circ . 4 1\n  circ c 4 1\nsrev s 4 c\n circ c 4 2", 4, 7,
     "name 'c' is already used by the circ at 2:8"},
    {"knots= with a word", "bspline2 a 8 1 2 [0 0] [1 0] knots=open", 1, 36,
     "knots= of bspline2 'a' must be clamped, uniform, closed or a list of numbers separated by commas; found "
     "'open'"},
    {"closed knots with too few points", "bspline2 a 8 3 3 [0 0] [1 0] [1 1] knots=closed", 1, 16,
     "bspline2 'a' has 3 control points; a B-spline of degree 3 needs at least 4"},
    {"weights= on a bspline", "bspline2 a 8 1 2 [0 0] [1 0] weights=1,1", 1, 30,
     "weights= applies only to nurbs, patch and nsurf; bspline2 'a' takes frames=, up=, tolerance= or knots="},
    {"weights= count", "nurbs2 a 8 1 2 [0 0] [1 0] weights=1,1,1", 1, 36,
     "nurbs2 'a' has 3 weights for 2 control points; give one weight per point"},
    {"weights= zero", "nurbs3 a 8 1 2 [0 0 0] [1 0 0] weights=1,0", 1, 40,
     "weight 2 of nurbs3 'a' must be positive (a NURBS needs weights > 0)"},
    {"hermite2 with an odd count", "hermite2 h 8 3 [0 0] [1 0] [1 1]", 1, 14,
     "hermite2 'h' has 3 points and tangents; a Hermite spline takes them in pairs (a point, then its tangent), at "
     "least 2 pairs: an even COUNT of 4 or more"},
    {"catmull2 with one point", "catmull2 c 8 1 [0 0]", 1, 14,
     "catmull2 'c' has 1 point; a spline through points needs at least 2"},
    {"catmull2 with one distinct point", "catmull2 c 8 3 [0 0] [0 0] [0 0]", 1, 14,
     "catmull2 'c' has no two distinct points; a Catmull-Rom spline needs at least 2"},
    {"closed interp with two points", "interp2 c 8 3 [0 0] [1 0] [0 0] closed=yes", 1, 40,
     "interp2 'c' is closed but has 2 distinct points; a closed spline needs at least 3"},
    {"bad param=", "catmull2 c 8 2 [0 0] [1 0] param=chord", 1, 34,
     "param= of catmull2 'c' must be uniform, chordal or centripetal, found 'chord'"},
    {"param= on interp", "interp2 c 8 2 [0 0] [1 0] param=uniform", 1, 27,
     "param= applies only to catmull; interp2 'c' takes frames=, up=, tolerance= or closed="},
    {"bad closed=", "interp3 c 8 2 [0 0 0] [1 0 0] closed=maybe", 1, 38,
     "closed= of interp3 'c' must be yes or no, found 'maybe'"},
    {"bad tolerance=", "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1] tolerance=-1", 1, 46,
     "tolerance= of bez2 'a' must be one positive number (a distance in model units), found '-1'"},

    {"3D swept kind as a profile", "bezier3 a 8 1 2 [0 0 1] [1 0 0]\nsrev s 4 a", 2, 10,
     "the profile of srev 's' must be a 2D curve (bez2, bsp2, circ, bezier2, bspline2, nurbs2, hermite2, catmull2, "
     "interp2 or conic2), but 'a' at 1:9 is a bezier3"},
    {"cmr2", "cmr2 p 8 4 [0 0] [1 0] [1 1] [0 1]", 1, 1,
     "unknown object type 'cmr2'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg "
     "(swept "
     "writes Catmull-Rom splines as "
     "catmull2 "
     "and catmull3)"},
    {"bspline without its number", "bspline a 8 3 4 [0 0] [1 0] [1 1] [0 1]", 1, 1,
     "unknown object type 'bspline'; expected bez2, bez3, bsp2, bsp3, circ, srev or gcyl, or one of swept's bezier, "
     "bspline, nurbs, hermite, catmull or interp (each with 2 or 3), or conic2, patch, nsurf, bpt, loft, extrude, text "
     "or svg "
     "(did you mean 'bspline2'?)"},
};

TEST(SwpParseErrors, EachBrokenModelGivesItsFirstErrorAtItsPlace) {
    std::size_t count = 0;
    for (const BrokenModel& c : kBrokenModels) {
        SCOPED_TRACE(std::string(c.what) + ": " + c.text);
        const ParseResult r = parseSwp(c.text, "broken.swp");
        EXPECT_FALSE(r.model.has_value());
        ASSERT_FALSE(r.errors.empty());
        const Diagnostic& e = r.errors[0];
        EXPECT_EQ(e.severity, Diagnostic::Severity::Error);
        EXPECT_EQ(e.file, "broken.swp");
        EXPECT_EQ(e.loc.line, c.line) << e.message;
        EXPECT_EQ(e.loc.column, c.column) << e.message;
        if (c.part)
            EXPECT_NE(e.message.find(c.message), std::string::npos) << e.message;
        else
            EXPECT_EQ(e.message, c.message);
        EXPECT_EQ(r.errors.size(), c.errors) << describe(r.errors);
        ++count;
    }
    EXPECT_GE(count, 40u);
}

/// A model of the table above and the same model repaired where its error is.
struct Repair {
    const char* broken;
    const char* fixed;
};

TEST(SwpParseErrors, EveryBrokenModelIsFineOnceRepaired) {
    // The table's models differ from good ones only where the error is:
    // a check that the table exercises what it says.
    const Repair repairs[] = {
        {"bez2 a 4 5\n[0 0] [1 0] [1 1] [0 1] [0 2]", "bez2 a 4 4\n[0 0] [1 0] [1 1] [0 1]"},
        {"bez2 a 4 4\n[1,0] [1 0] [1 1] [0 1]", "bez2 a 4 4\n[1 0] [1 0] [1 1] [0 1]"},
        {"srev s 4 c\ncirc c 4 1", "circ c 4 1\nsrev s 4 c"},
        {"circ c 4 1 frames=bad", "circ c 4 1 frames=mit"},
        {"circ c 4 1 up=1,2", "circ c 4 1 up=1,2,0"},
        {"circ c 4 1\nsrev s 4 c axis=w", "circ c 4 1\nsrev s 4 c axis=z"},
        {"bez2 a 4 4 [0 0] [1 0]\nsrev s 4 a", "bez2 a 4 4 [0 0] [1 0] [1 1] [0 1]\nsrev s 4 a"},
    };
    for (const Repair& p : repairs) {
        SCOPED_TRACE(p.fixed);
        EXPECT_FALSE(parseSwp(p.broken, "b.swp").errors.empty());
        const ParseResult r = parseSwp(p.fixed, "f.swp");
        EXPECT_TRUE(r.model.has_value()) << describe(r.errors);
    }
}

TEST(SwpParseErrors, ReportsSeveralErrorsInOneRun) {
    // After an error the parser resumes at the next keyword.
    // (An unknown word met while skipping a broken object is skipped with it,
    // so the unknown keyword comes after a complete object.)
    const char* text =
        "bez2 a 4 5 [0 0] [1 0] [1 1] [0 1] [0 2]\n"  // 1:10 count
        "bez4 x 1 2 3\n"                              // 2:1 keyword
        "circ c 0 1\n"                                // 3:8 STEPS
        "bsp2 b 4 4 [0 0] [1,0] [1 1] [0 1]\n"        // 4:20 comma
        "circ d 4 1 frames=bad\n"                     // 5:19 option
        "srev s 4 nosuch\n";                          // 6:10 reference
    const ParseResult r = parseSwp(text, "several.swp");
    EXPECT_FALSE(r.model.has_value());
    const std::vector<std::pair<int, int>> expected = {{1, 10}, {2, 1}, {3, 8}, {4, 20}, {5, 19}, {6, 10}};
    ASSERT_EQ(r.errors.size(), expected.size()) << describe(r.errors);
    for (std::size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(r.errors[i].loc.line, expected[i].first) << describe(r.errors);
        EXPECT_EQ(r.errors[i].loc.column, expected[i].second) << describe(r.errors);
    }
}

TEST(SwpParseErrors, AnErrorInACurveDoesNotCascade) {
    // The surfaces that use a broken curve are not told that it "is not
    // defined": the only error is the curve's own.
    const struct {
        const char* curve;
        int line, column;
    } broken[] = {
        {"bez2 a 4 4 [0 0] [1,0] [1 1] [0 1]", 1, 20},
        {"bez2 a 4 4 [0 0] [1 0] [1 1]", 2, 1},
        {"bez2 a 0 4 [0 0] [1 0] [1 1] [0 1]", 1, 8},
        {"bez2 a 4 [0 0] [1 0] [1 1] [0 1]", 1, 10},
        {"bez2 a 4 4 [0 0] [1 0] [1 1] [0 1 2]", 1, 35},
        {"bsp2 a 4 4 [0 0] [1 0] [1 1] [0 1e999]", 1, 33},
        {"circ a 4 x", 1, 10},
        {"circ a -1 1", 1, 8},
        {"circ a 4 1 frames=bad", 1, 19},
        {"bsp2 a 4 3 [0 0] [1 0] [1 1]", 1, 10},
    };
    for (const auto& b : broken) {
        const std::string text =
            std::string(b.curve) + "\ncirc c 4 1\nsrev s 4 a\ngcyl g a c\ngcyl h c a\nsrev t 4 a axis=x\n";
        SCOPED_TRACE(text);
        const ParseResult r = parseSwp(text, "cascade.swp");
        EXPECT_FALSE(r.model.has_value());
        ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
        EXPECT_EQ(r.errors[0].loc.line, b.line);
        EXPECT_EQ(r.errors[0].loc.column, b.column);
    }
}

TEST(SwpParseErrors, ErrorsStopAtTheLimit) {
    std::string text;
    for (int i = 0; i < 150; ++i) text += "circ c" + std::to_string(i) + " 0 1\n";
    const ParseResult r = parseSwp(text, "many.swp");
    ASSERT_EQ(r.errors.size(), kMaxParseErrors + 1);
    EXPECT_EQ(r.errors[kMaxParseErrors - 1].loc.line, static_cast<int>(kMaxParseErrors));
    EXPECT_EQ(r.errors.back().message, "too many errors (100 reported); stopping here");
    // At the place of the first error not reported.
    EXPECT_EQ(r.errors.back().loc.line, static_cast<int>(kMaxParseErrors) + 1);
    EXPECT_EQ(r.errors.back().loc.column, 11);
}

TEST(SwpParseErrors, ReferenceErrorsRespectTheLimit) {
    // 50 surfaces with undefined profiles, then 100 broken curves.
    std::string text;
    for (int i = 0; i < 50; ++i) text += "srev s" + std::to_string(i) + " 4 nosuch" + std::to_string(i) + "\n";
    for (int i = 0; i < 100; ++i) text += "circ c" + std::to_string(i) + " 0 1\n";
    const ParseResult r = parseSwp(text, "many.swp");
    EXPECT_LE(r.errors.size(), kMaxParseErrors + 1) << r.errors.size() << " errors";
}

TEST(SwpParseErrors, OptionErrorsRespectTheLimit) {
    std::string text = "circ c 4 1";
    for (int i = 0; i < 300; ++i) text += " foo=1";
    const ParseResult r = parseSwp(text, "many.swp");
    EXPECT_LE(r.errors.size(), kMaxParseErrors + 1) << r.errors.size() << " errors";
}

TEST(SwpParseErrors, TwoErrorsOfOneObjectRespectTheLimit) {
    // 98 errors, then an object with two (a bad count and a duplicate name).
    std::string text;
    for (int i = 0; i < 98; ++i) text += "circ c" + std::to_string(i) + " 0 1\n";
    text += "bez2 a 4 5 [0 0] [0 0] [0 0] [0 0] [0 0]\nbez2 a 4 5 [0 0] [0 0] [0 0] [0 0] [0 0]\ncirc q 0 1\n";
    const ParseResult r = parseSwp(text, "many.swp");
    EXPECT_LE(r.errors.size(), kMaxParseErrors + 1) << r.errors.size() << " errors";
}

TEST(SwpParseErrors, MalformedExponentIsAnError) {
    // The course's `>> float` takes "2e" whole and fails (README §6.5: the
    // stream fails and the course silently stops), so swept must report it
    // rather than read 2 and take 'e' as the closing delimiter.
    ASSERT_EQ(courseParse("bez2 a 4 4\n[0 2e [1 0] [1 1] [0 1]").outcome, CourseResult::Outcome::Truncated);
    const ParseResult r = parseSwp("bez2 a 4 4\n[0 2e [1 0] [1 1] [0 1]", "e.swp");
    EXPECT_FALSE(r.model.has_value());
    ASSERT_FALSE(r.errors.empty());
    EXPECT_EQ(r.errors[0].loc.line, 2);
    EXPECT_EQ(r.errors[0].loc.column, 4);
    EXPECT_NE(r.errors[0].message.find("'2e'"), std::string::npos) << r.errors[0].message;
}

TEST(SwpParseErrors, SelfReferenceIsNotCalledLater) {
    // "srev s 4 s": 's' is the srev itself, not a curve defined later.
    const ParseResult r = parseSwp("srev s 4 s", "self.swp");
    ASSERT_EQ(r.errors.size(), 1u) << describe(r.errors);
    EXPECT_EQ(r.errors[0].loc.line, 1);
    EXPECT_EQ(r.errors[0].loc.column, 10);
    const std::string& m = r.errors[0].message;
    EXPECT_EQ(m.find("later"), std::string::npos) << m;
    EXPECT_TRUE(m.find("itself") != std::string::npos || m.find("surface") != std::string::npos) << m;
}

TEST(SwpParseErrors, DiagnosticsNameTheFile) {
    const ParseResult r = parseSwp("circ c 4 1\nsrev s 4 nosuch", "dir/model.swp");
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(formatDiagnostic(r.errors[0]),
              "dir/model.swp:2:10: error: the profile of srev 's' refers to 'nosuch', which is not defined");
}

TEST(SwpParseErrors, WarningsDoNotStopTheModel) {
    const ParseResult r = parseSwp("circ c 4 1\nsrev s 2 c", "w.swp");
    ASSERT_TRUE(r.model.has_value()) << describe(r.errors);
    ASSERT_EQ(r.warnings.size(), 1u);
    EXPECT_EQ(r.warnings[0].severity, Diagnostic::Severity::Warning);
    EXPECT_EQ(r.warnings[0].loc.line, 2);
    EXPECT_EQ(r.warnings[0].loc.column, 8);
    EXPECT_NE(r.warnings[0].message.find("at least 3"), std::string::npos) << r.warnings[0].message;
}

}  // namespace
}  // namespace swept::test

/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_fx_basic_ ## ID
#endif

#include <math.h>

#ifndef casadi_real
#define casadi_real double
#endif

/* Math calls in the precision of casadi_real: NNOSC_M(sin) is sinf when
 * casadi_real is float, sin when it is double. */
#define NNOSC_CAT_(a, b) a##b
#define NNOSC_CAT(a, b) NNOSC_CAT_(a, b)
#define NNOSC_REAL_IS_double 0
#define NNOSC_REAL_IS_float 1
#if NNOSC_CAT(NNOSC_REAL_IS_, casadi_real)
#define NNOSC_M(fn) fn##f
#else
#define NNOSC_M(fn) fn
#endif

#ifndef casadi_int
#define casadi_int long long int
#endif

/* Add prefix to internal symbols */
#define casadi_f0 CASADI_PREFIX(f0)
#define casadi_s0 CASADI_PREFIX(s0)
#define casadi_sign CASADI_PREFIX(sign)
#define casadi_sq CASADI_PREFIX(sq)

/* Symbol visibility in DLLs */
#ifndef CASADI_SYMBOL_EXPORT
  #if defined(_WIN32) || defined(__WIN32__) || defined(__CYGWIN__)
    #if defined(STATIC_LINKED)
      #define CASADI_SYMBOL_EXPORT
    #else
      #define CASADI_SYMBOL_EXPORT __declspec(dllexport)
    #endif
  #elif defined(__GNUC__) && defined(GCC_HASCLASSVISIBILITY)
    #define CASADI_SYMBOL_EXPORT __attribute__ ((visibility ("default")))
  #else
    #define CASADI_SYMBOL_EXPORT
  #endif
#endif

casadi_real casadi_sq(casadi_real x) { return x*x;}

casadi_real casadi_sign(casadi_real x) { return x<0 ? -1 : x>0 ? 1 : x;}

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void puma560_fx_basic_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_fx_basic_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_fx_basic_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};

/* puma560_fx_basic:(q[6],qd[6])->(fx[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=6.7183000000000004e-01;
  a01=arg[0]? arg[0][0] : 0;
  a02=NNOSC_M(cos)(a01);
  a03=(a00*a02);
  a04=2.2204460492503131e-16;
  a05=4.3180000000000002e-01;
  a01=NNOSC_M(sin)(a01);
  a06=arg[0]? arg[0][1] : 0;
  a07=NNOSC_M(cos)(a06);
  a08=(a01*a07);
  a06=NNOSC_M(sin)(a06);
  a09=(a04*a06);
  a10=(a02*a09);
  a08=(a08+a10);
  a10=(a05*a08);
  a11=2.0299999999999999e-02;
  a12=arg[0]? arg[0][2] : 0;
  a13=NNOSC_M(cos)(a12);
  a14=(a08*a13);
  a15=(a04*a07);
  a16=(a02*a15);
  a17=4.9303806576313238e-32;
  a18=(a17*a06);
  a18=(a06+a18);
  a19=(a01*a18);
  a16=(a16-a19);
  a12=NNOSC_M(sin)(a12);
  a19=(a16*a12);
  a14=(a14+a19);
  a19=(a11*a14);
  a20=1.5004999999999999e-01;
  a21=(a20*a02);
  a19=(a19-a21);
  a19=(a10+a19);
  a16=(a16*a13);
  a21=(a08*a12);
  a16=(a16-a21);
  a21=(a04*a02);
  a21=(a16-a21);
  a22=(a05*a21);
  a22=(a19+a22);
  a23=(a04*a22);
  a24=(a05*a06);
  a24=(a00+a24);
  a25=(a06*a13);
  a26=(a07*a12);
  a25=(a25+a26);
  a26=(a11*a25);
  a27=3.3317792969000945e-17;
  a26=(a26+a27);
  a26=(a24+a26);
  a27=(a07*a13);
  a06=(a06*a12);
  a27=(a27-a06);
  a06=(a27+a17);
  a28=(a05*a06);
  a28=(a26+a28);
  a29=(a28*a02);
  a23=(a23+a29);
  a03=(a03-a23);
  a00=(a00*a01);
  a23=(a28*a01);
  a07=(a02*a07);
  a09=(a01*a09);
  a07=(a07-a09);
  a09=(a05*a07);
  a29=(a07*a13);
  a18=(a02*a18);
  a15=(a01*a15);
  a18=(a18+a15);
  a15=(a18*a12);
  a29=(a29-a15);
  a11=(a11*a29);
  a20=(a20*a01);
  a11=(a11+a20);
  a11=(a09+a11);
  a20=(a04*a01);
  a12=(a07*a12);
  a18=(a18*a13);
  a12=(a12+a18);
  a20=(a20-a12);
  a05=(a05*a20);
  a05=(a11+a05);
  a18=(a04*a05);
  a23=(a23-a18);
  a00=(a00-a23);
  a23=casadi_sq(a22);
  a18=casadi_sq(a05);
  a23=(a23+a18);
  a18=1.;
  a23=(a23+a18);
  a23=NNOSC_M(sqrt)(a23);
  a18=(a05/a23);
  a13=(a00*a18);
  a15=(a22/a23);
  a30=(a03*a15);
  a13=(a13-a30);
  a30=(a04/a23);
  a13=(a13+a30);
  a30=(a13*a15);
  a03=(a03+a30);
  a30=casadi_sq(a03);
  a31=(a13*a18);
  a00=(a00-a31);
  a31=casadi_sq(a00);
  a30=(a30+a31);
  a31=(a05*a02);
  a32=(a22*a01);
  a31=(a31+a32);
  a32=casadi_sq(a31);
  a30=(a30+a32);
  a32=casadi_sq(a01);
  a30=(a30+a32);
  a32=casadi_sq(a02);
  a30=(a30+a32);
  a32=(a13/a23);
  a32=(a04-a32);
  a33=casadi_sq(a32);
  a30=(a30+a33);
  a30=NNOSC_M(sqrt)(a30);
  a03=(a03/a30);
  a33=arg[0]? arg[0][3] : 0;
  a34=NNOSC_M(cos)(a33);
  a35=(a04*a34);
  a36=(a27*a35);
  a37=(a04*a34);
  a36=(a36-a37);
  a33=NNOSC_M(sin)(a33);
  a37=(a17*a33);
  a37=(a33+a37);
  a38=(a25*a37);
  a36=(a36-a38);
  a38=arg[0]? arg[0][4] : 0;
  a39=NNOSC_M(cos)(a38);
  a40=(a04*a39);
  a41=(a36*a40);
  a42=(a06*a39);
  a41=(a41+a42);
  a25=(a25*a34);
  a42=(a04*a33);
  a27=(a27*a42);
  a43=(a04*a33);
  a27=(a27-a43);
  a25=(a25+a27);
  a38=NNOSC_M(sin)(a38);
  a17=(a17*a38);
  a38=(a38+a17);
  a25=(a25*a38);
  a41=(a41-a25);
  a25=(a04*a06);
  a25=(a25-a36);
  a36=(a04*a25);
  a41=(a41+a36);
  a36=(a22*a41);
  a17=(a16*a35);
  a27=(a02*a34);
  a17=(a17+a27);
  a27=(a14*a37);
  a17=(a17-a27);
  a27=(a17*a40);
  a43=(a21*a39);
  a27=(a27+a43);
  a14=(a14*a34);
  a16=(a16*a42);
  a43=(a02*a33);
  a16=(a16+a43);
  a14=(a14+a16);
  a14=(a14*a38);
  a27=(a27-a14);
  a14=(a04*a21);
  a14=(a14-a17);
  a17=(a04*a14);
  a27=(a27+a17);
  a17=(a28*a27);
  a36=(a36-a17);
  a17=(a22*a41);
  a16=(a28*a27);
  a17=(a17-a16);
  a36=(a36-a17);
  a39=(a20*a39);
  a37=(a29*a37);
  a35=(a12*a35);
  a17=(a01*a34);
  a35=(a35+a17);
  a37=(a37+a35);
  a40=(a37*a40);
  a39=(a39-a40);
  a29=(a29*a34);
  a12=(a12*a42);
  a33=(a01*a33);
  a12=(a12+a33);
  a29=(a29-a12);
  a29=(a29*a38);
  a39=(a39-a29);
  a29=(a04*a20);
  a37=(a37+a29);
  a29=(a04*a37);
  a39=(a39+a29);
  a29=(a28*a39);
  a38=(a05*a41);
  a29=(a29-a38);
  a38=(a28*a39);
  a12=(a05*a41);
  a38=(a38-a12);
  a29=(a29-a38);
  a38=(a29*a18);
  a12=(a36*a15);
  a38=(a38-a12);
  a12=(a41/a23);
  a38=(a38+a12);
  a12=(a38*a15);
  a36=(a36+a12);
  a12=(a36*a03);
  a33=(a38*a18);
  a29=(a29-a33);
  a00=(a00/a30);
  a33=(a29*a00);
  a12=(a12+a33);
  a33=(a05*a27);
  a42=(a22*a39);
  a33=(a33-a42);
  a42=(a05*a27);
  a34=(a22*a39);
  a42=(a42-a34);
  a33=(a33-a42);
  a31=(a31/a30);
  a42=(a33*a31);
  a12=(a12+a42);
  a42=(a01/a30);
  a34=(a39*a42);
  a12=(a12+a34);
  a34=(a02/a30);
  a40=(a27*a34);
  a12=(a12-a40);
  a40=(a38/a23);
  a41=(a41-a40);
  a32=(a32/a30);
  a40=(a41*a32);
  a12=(a12+a40);
  a40=(a12*a03);
  a36=(a36-a40);
  a40=9.5878860406628523e-17;
  a08=(a40*a08);
  a35=(a24*a02);
  a08=(a08+a35);
  a35=(a04*a22);
  a17=(a28*a02);
  a35=(a35+a17);
  a08=(a08-a35);
  a24=(a24*a01);
  a40=(a40*a07);
  a24=(a24-a40);
  a40=(a28*a01);
  a07=(a04*a05);
  a40=(a40-a07);
  a24=(a24-a40);
  a40=(a24*a18);
  a07=(a08*a15);
  a40=(a40-a07);
  a07=(a04/a23);
  a40=(a40+a07);
  a07=(a40*a15);
  a08=(a08+a07);
  a07=(a08*a03);
  a35=(a40*a18);
  a24=(a24-a35);
  a35=(a24*a00);
  a07=(a07+a35);
  a35=(a05*a02);
  a17=(a22*a01);
  a35=(a35+a17);
  a09=(a09*a02);
  a10=(a10*a01);
  a09=(a09+a10);
  a35=(a35-a09);
  a09=(a35*a31);
  a07=(a07+a09);
  a09=(a01*a42);
  a07=(a07+a09);
  a09=(a02*a34);
  a07=(a07+a09);
  a09=(a40/a23);
  a04=(a04-a09);
  a09=(a04*a32);
  a07=(a07+a09);
  a09=(a07*a03);
  a08=(a08-a09);
  a09=casadi_sq(a08);
  a10=(a07*a00);
  a24=(a24-a10);
  a10=casadi_sq(a24);
  a09=(a09+a10);
  a10=(a07*a31);
  a35=(a35-a10);
  a10=casadi_sq(a35);
  a09=(a09+a10);
  a10=(a07*a42);
  a01=(a01-a10);
  a10=casadi_sq(a01);
  a09=(a09+a10);
  a10=(a07*a34);
  a10=(a10-a02);
  a02=casadi_sq(a10);
  a09=(a09+a02);
  a02=(a07*a32);
  a04=(a04-a02);
  a02=casadi_sq(a04);
  a09=(a09+a02);
  a09=NNOSC_M(sqrt)(a09);
  a08=(a08/a09);
  a02=(a36*a08);
  a17=(a12*a00);
  a29=(a29-a17);
  a24=(a24/a09);
  a17=(a29*a24);
  a02=(a02+a17);
  a17=(a12*a31);
  a33=(a33-a17);
  a35=(a35/a09);
  a17=(a33*a35);
  a02=(a02+a17);
  a17=(a12*a42);
  a39=(a39-a17);
  a01=(a01/a09);
  a17=(a39*a01);
  a02=(a02+a17);
  a17=(a12*a34);
  a27=(a27+a17);
  a10=(a10/a09);
  a17=(a27*a10);
  a02=(a02+a17);
  a17=(a12*a32);
  a41=(a41-a17);
  a04=(a04/a09);
  a17=(a41*a04);
  a02=(a02+a17);
  a17=(a02*a08);
  a36=(a36-a17);
  a17=(a19*a06);
  a16=(a26*a21);
  a17=(a17-a16);
  a16=(a22*a06);
  a43=(a28*a21);
  a16=(a16-a43);
  a17=(a17-a16);
  a26=(a26*a20);
  a16=(a11*a06);
  a26=(a26-a16);
  a16=(a28*a20);
  a43=(a05*a06);
  a16=(a16-a43);
  a26=(a26-a16);
  a16=(a26*a18);
  a43=(a17*a15);
  a16=(a16-a43);
  a43=(a06/a23);
  a16=(a16+a43);
  a43=(a16*a15);
  a17=(a17+a43);
  a43=(a17*a03);
  a44=(a16*a18);
  a26=(a26-a44);
  a44=(a26*a00);
  a43=(a43+a44);
  a11=(a11*a21);
  a19=(a19*a20);
  a11=(a11-a19);
  a19=(a05*a21);
  a44=(a22*a20);
  a19=(a19-a44);
  a11=(a11-a19);
  a19=(a11*a31);
  a43=(a43+a19);
  a19=(a20*a42);
  a43=(a43+a19);
  a19=(a21*a34);
  a43=(a43-a19);
  a19=(a16/a23);
  a06=(a06-a19);
  a19=(a06*a32);
  a43=(a43+a19);
  a19=(a43*a03);
  a17=(a17-a19);
  a19=(a17*a08);
  a44=(a43*a00);
  a26=(a26-a44);
  a44=(a26*a24);
  a19=(a19+a44);
  a44=(a43*a31);
  a11=(a11-a44);
  a44=(a11*a35);
  a19=(a19+a44);
  a44=(a43*a42);
  a20=(a20-a44);
  a44=(a20*a01);
  a19=(a19+a44);
  a44=(a43*a34);
  a21=(a21+a44);
  a44=(a21*a10);
  a19=(a19+a44);
  a44=(a43*a32);
  a06=(a06-a44);
  a44=(a06*a04);
  a19=(a19+a44);
  a44=(a19*a08);
  a17=(a17-a44);
  a44=casadi_sq(a17);
  a45=(a19*a24);
  a26=(a26-a45);
  a45=casadi_sq(a26);
  a44=(a44+a45);
  a45=(a19*a35);
  a11=(a11-a45);
  a45=casadi_sq(a11);
  a44=(a44+a45);
  a45=(a19*a01);
  a20=(a20-a45);
  a45=casadi_sq(a20);
  a44=(a44+a45);
  a45=(a19*a10);
  a21=(a21-a45);
  a45=casadi_sq(a21);
  a44=(a44+a45);
  a45=(a19*a04);
  a06=(a06-a45);
  a45=casadi_sq(a06);
  a44=(a44+a45);
  a44=NNOSC_M(sqrt)(a44);
  a17=(a17/a44);
  a45=(a36*a17);
  a46=(a02*a24);
  a29=(a29-a46);
  a26=(a26/a44);
  a46=(a29*a26);
  a45=(a45+a46);
  a46=(a02*a35);
  a33=(a33-a46);
  a11=(a11/a44);
  a46=(a33*a11);
  a45=(a45+a46);
  a46=(a02*a01);
  a39=(a39-a46);
  a20=(a20/a44);
  a46=(a39*a20);
  a45=(a45+a46);
  a46=(a02*a10);
  a27=(a27-a46);
  a21=(a21/a44);
  a46=(a27*a21);
  a45=(a45+a46);
  a46=(a02*a04);
  a41=(a41-a46);
  a06=(a06/a44);
  a46=(a41*a06);
  a45=(a45+a46);
  a46=(a45*a17);
  a36=(a36-a46);
  a46=(a22*a25);
  a47=(a28*a14);
  a46=(a46-a47);
  a47=(a22*a25);
  a48=(a28*a14);
  a47=(a47-a48);
  a46=(a46-a47);
  a47=(a28*a37);
  a48=(a05*a25);
  a47=(a47-a48);
  a28=(a28*a37);
  a48=(a05*a25);
  a28=(a28-a48);
  a47=(a47-a28);
  a28=(a47*a18);
  a48=(a46*a15);
  a28=(a28-a48);
  a48=(a25/a23);
  a28=(a28+a48);
  a48=(a28*a15);
  a46=(a46+a48);
  a48=(a46*a03);
  a49=(a28*a18);
  a47=(a47-a49);
  a49=(a47*a00);
  a48=(a48+a49);
  a49=(a05*a14);
  a50=(a22*a37);
  a49=(a49-a50);
  a05=(a05*a14);
  a22=(a22*a37);
  a05=(a05-a22);
  a49=(a49-a05);
  a05=(a49*a31);
  a48=(a48+a05);
  a05=(a37*a42);
  a48=(a48+a05);
  a05=(a14*a34);
  a48=(a48-a05);
  a05=(a28/a23);
  a25=(a25-a05);
  a05=(a25*a32);
  a48=(a48+a05);
  a05=(a48*a03);
  a46=(a46-a05);
  a05=(a46*a08);
  a22=(a48*a00);
  a47=(a47-a22);
  a22=(a47*a24);
  a05=(a05+a22);
  a22=(a48*a31);
  a49=(a49-a22);
  a22=(a49*a35);
  a05=(a05+a22);
  a22=(a48*a42);
  a37=(a37-a22);
  a22=(a37*a01);
  a05=(a05+a22);
  a22=(a48*a34);
  a14=(a14+a22);
  a22=(a14*a10);
  a05=(a05+a22);
  a22=(a48*a32);
  a25=(a25-a22);
  a22=(a25*a04);
  a05=(a05+a22);
  a22=(a05*a08);
  a46=(a46-a22);
  a22=(a46*a17);
  a50=(a05*a24);
  a47=(a47-a50);
  a50=(a47*a26);
  a22=(a22+a50);
  a50=(a05*a35);
  a49=(a49-a50);
  a50=(a49*a11);
  a22=(a22+a50);
  a50=(a05*a01);
  a37=(a37-a50);
  a50=(a37*a20);
  a22=(a22+a50);
  a50=(a05*a10);
  a14=(a14-a50);
  a50=(a14*a21);
  a22=(a22+a50);
  a50=(a05*a04);
  a25=(a25-a50);
  a50=(a25*a06);
  a22=(a22+a50);
  a50=(a22*a17);
  a46=(a46-a50);
  a50=casadi_sq(a46);
  a51=(a22*a26);
  a47=(a47-a51);
  a51=casadi_sq(a47);
  a50=(a50+a51);
  a51=(a22*a11);
  a49=(a49-a51);
  a51=casadi_sq(a49);
  a50=(a50+a51);
  a51=(a22*a20);
  a37=(a37-a51);
  a51=casadi_sq(a37);
  a50=(a50+a51);
  a51=(a22*a21);
  a14=(a14-a51);
  a51=casadi_sq(a14);
  a50=(a50+a51);
  a51=(a22*a06);
  a25=(a25-a51);
  a51=casadi_sq(a25);
  a50=(a50+a51);
  a50=NNOSC_M(sqrt)(a50);
  a46=(a46/a50);
  a51=(a36*a46);
  a52=(a45*a26);
  a29=(a29-a52);
  a47=(a47/a50);
  a52=(a29*a47);
  a51=(a51+a52);
  a52=(a45*a11);
  a33=(a33-a52);
  a49=(a49/a50);
  a52=(a33*a49);
  a51=(a51+a52);
  a52=(a45*a20);
  a39=(a39-a52);
  a37=(a37/a50);
  a52=(a39*a37);
  a51=(a51+a52);
  a52=(a45*a21);
  a27=(a27-a52);
  a14=(a14/a50);
  a52=(a27*a14);
  a51=(a51+a52);
  a52=(a45*a06);
  a41=(a41-a52);
  a25=(a25/a50);
  a52=(a41*a25);
  a51=(a51+a52);
  a52=(a51*a46);
  a36=(a36-a52);
  a52=casadi_sq(a36);
  a53=(a51*a47);
  a29=(a29-a53);
  a53=casadi_sq(a29);
  a52=(a52+a53);
  a53=(a51*a49);
  a33=(a33-a53);
  a53=casadi_sq(a33);
  a52=(a52+a53);
  a53=(a51*a37);
  a39=(a39-a53);
  a53=casadi_sq(a39);
  a52=(a52+a53);
  a53=(a51*a14);
  a27=(a27-a53);
  a53=casadi_sq(a27);
  a52=(a52+a53);
  a53=(a51*a25);
  a41=(a41-a53);
  a53=casadi_sq(a41);
  a52=(a52+a53);
  a52=NNOSC_M(sqrt)(a52);
  a36=(a36/a52);
  a36=(a36/a52);
  a53=(a12*a36);
  a03=(a03-a53);
  a53=(a51*a36);
  a46=(a46-a53);
  a46=(a46/a50);
  a53=(a48*a46);
  a03=(a03-a53);
  a53=(a45*a36);
  a17=(a17-a53);
  a53=(a22*a46);
  a17=(a17-a53);
  a17=(a17/a44);
  a53=(a43*a17);
  a03=(a03-a53);
  a53=(a02*a36);
  a08=(a08-a53);
  a53=(a05*a46);
  a08=(a08-a53);
  a53=(a19*a17);
  a08=(a08-a53);
  a08=(a08/a09);
  a53=(a07*a08);
  a03=(a03-a53);
  a03=(a03/a30);
  a53=9.4968686418249995e+00;
  a54=arg[1]? arg[1][1] : 0;
  a53=(a53*a54);
  a55=1.0619777500000000e+01;
  a56=5.3098887499999998e+00;
  a57=-3.9999999999999994e+02;
  a58=casadi_sq(a54);
  a58=(a57*a58);
  a58=NNOSC_M(exp)(a58);
  a56=(a56*a58);
  a55=(a55+a56);
  a54=casadi_sign(a54);
  a55=(a55*a54);
  a53=(a53+a55);
  a55=(a03*a53);
  a54=(a38*a36);
  a15=(a15+a54);
  a54=(a28*a46);
  a15=(a15+a54);
  a54=(a16*a17);
  a15=(a15+a54);
  a54=(a40*a08);
  a15=(a15+a54);
  a03=(a13*a03);
  a15=(a15+a03);
  a15=(a15/a23);
  a03=5.8018217679507993e+00;
  a54=arg[1]? arg[1][0] : 0;
  a03=(a03*a54);
  a56=2.5983606500000004e+01;
  a58=1.2991803250000002e+01;
  a59=casadi_sq(a54);
  a59=(a57*a59);
  a59=NNOSC_M(exp)(a59);
  a58=(a58*a59);
  a56=(a56+a58);
  a54=casadi_sign(a54);
  a56=(a56*a54);
  a03=(a03+a56);
  a15=(a15*a03);
  a55=(a55-a15);
  a15=3.9804259903721997e+00;
  a56=arg[1]? arg[1][2] : 0;
  a15=(a15*a56);
  a54=6.3641965500000000e+00;
  a58=3.1820982750000000e+00;
  a59=casadi_sq(a56);
  a59=(a57*a59);
  a59=NNOSC_M(exp)(a59);
  a58=(a58*a59);
  a54=(a54+a58);
  a56=casadi_sign(a56);
  a54=(a54*a56);
  a15=(a15+a54);
  a08=(a08*a15);
  a55=(a55+a08);
  a08=4.1164522969715200e-01;
  a54=arg[1]? arg[1][3] : 0;
  a08=(a08*a54);
  a56=1.0683114199999999e+00;
  a58=5.3415570999999995e-01;
  a59=casadi_sq(a54);
  a59=(a57*a59);
  a59=NNOSC_M(exp)(a59);
  a58=(a58*a59);
  a56=(a56+a58);
  a54=casadi_sign(a54);
  a56=(a56*a54);
  a08=(a08+a56);
  a17=(a17*a08);
  a55=(a55+a17);
  a17=4.2728302093539999e-01;
  a56=arg[1]? arg[1][4] : 0;
  a17=(a17*a56);
  a54=8.5444523999999999e-01;
  a58=4.2722262000000000e-01;
  a59=casadi_sq(a56);
  a59=(a57*a59);
  a59=NNOSC_M(exp)(a59);
  a58=(a58*a59);
  a54=(a54+a58);
  a56=casadi_sign(a56);
  a54=(a54*a56);
  a17=(a17+a54);
  a46=(a46*a17);
  a55=(a55+a46);
  a46=2.1582325327320001e-01;
  a54=arg[1]? arg[1][5] : 0;
  a46=(a46*a54);
  a56=5.5443978000000005e-01;
  a58=2.7721989000000002e-01;
  a59=casadi_sq(a54);
  a57=(a57*a59);
  a57=NNOSC_M(exp)(a57);
  a58=(a58*a57);
  a56=(a56+a58);
  a54=casadi_sign(a54);
  a56=(a56*a54);
  a46=(a46+a56);
  a36=(a36*a46);
  a55=(a55+a36);
  if (res[0]!=0) res[0][0]=a55;
  a29=(a29/a52);
  a29=(a29/a52);
  a55=(a38*a29);
  a18=(a18-a55);
  a55=(a51*a29);
  a47=(a47-a55);
  a47=(a47/a50);
  a55=(a28*a47);
  a18=(a18-a55);
  a55=(a45*a29);
  a26=(a26-a55);
  a55=(a22*a47);
  a26=(a26-a55);
  a26=(a26/a44);
  a55=(a16*a26);
  a18=(a18-a55);
  a55=(a02*a29);
  a24=(a24-a55);
  a55=(a05*a47);
  a24=(a24-a55);
  a55=(a19*a26);
  a24=(a24-a55);
  a24=(a24/a09);
  a55=(a40*a24);
  a18=(a18-a55);
  a55=(a12*a29);
  a00=(a00-a55);
  a55=(a48*a47);
  a00=(a00-a55);
  a55=(a43*a26);
  a00=(a00-a55);
  a55=(a07*a24);
  a00=(a00-a55);
  a00=(a00/a30);
  a55=(a13*a00);
  a18=(a18-a55);
  a18=(a18/a23);
  a18=(a18*a03);
  a00=(a00*a53);
  a18=(a18+a00);
  a24=(a24*a15);
  a18=(a18+a24);
  a26=(a26*a08);
  a18=(a18+a26);
  a47=(a47*a17);
  a18=(a18+a47);
  a29=(a29*a46);
  a18=(a18+a29);
  if (res[0]!=0) res[0][1]=a18;
  a33=(a33/a52);
  a33=(a33/a52);
  a18=(a12*a33);
  a31=(a31-a18);
  a18=(a51*a33);
  a49=(a49-a18);
  a49=(a49/a50);
  a18=(a48*a49);
  a31=(a31-a18);
  a18=(a45*a33);
  a11=(a11-a18);
  a18=(a22*a49);
  a11=(a11-a18);
  a11=(a11/a44);
  a18=(a43*a11);
  a31=(a31-a18);
  a18=(a02*a33);
  a35=(a35-a18);
  a18=(a05*a49);
  a35=(a35-a18);
  a18=(a19*a11);
  a35=(a35-a18);
  a35=(a35/a09);
  a18=(a07*a35);
  a31=(a31-a18);
  a31=(a31/a30);
  a18=(a31*a53);
  a29=(a38*a33);
  a47=(a28*a49);
  a29=(a29+a47);
  a47=(a16*a11);
  a29=(a29+a47);
  a47=(a40*a35);
  a29=(a29+a47);
  a31=(a13*a31);
  a29=(a29+a31);
  a29=(a29/a23);
  a29=(a29*a03);
  a18=(a18-a29);
  a35=(a35*a15);
  a18=(a18+a35);
  a11=(a11*a08);
  a18=(a18+a11);
  a49=(a49*a17);
  a18=(a18+a49);
  a33=(a33*a46);
  a18=(a18+a33);
  if (res[0]!=0) res[0][2]=a18;
  a39=(a39/a52);
  a39=(a39/a52);
  a18=(a12*a39);
  a42=(a42-a18);
  a18=(a51*a39);
  a37=(a37-a18);
  a37=(a37/a50);
  a18=(a48*a37);
  a42=(a42-a18);
  a18=(a45*a39);
  a20=(a20-a18);
  a18=(a22*a37);
  a20=(a20-a18);
  a20=(a20/a44);
  a18=(a43*a20);
  a42=(a42-a18);
  a18=(a02*a39);
  a01=(a01-a18);
  a18=(a05*a37);
  a01=(a01-a18);
  a18=(a19*a20);
  a01=(a01-a18);
  a01=(a01/a09);
  a18=(a07*a01);
  a42=(a42-a18);
  a42=(a42/a30);
  a18=(a42*a53);
  a33=(a38*a39);
  a49=(a28*a37);
  a33=(a33+a49);
  a49=(a16*a20);
  a33=(a33+a49);
  a49=(a40*a01);
  a33=(a33+a49);
  a42=(a13*a42);
  a33=(a33+a42);
  a33=(a33/a23);
  a33=(a33*a03);
  a18=(a18-a33);
  a01=(a01*a15);
  a18=(a18+a01);
  a20=(a20*a08);
  a18=(a18+a20);
  a37=(a37*a17);
  a18=(a18+a37);
  a39=(a39*a46);
  a18=(a18+a39);
  if (res[0]!=0) res[0][3]=a18;
  a27=(a27/a52);
  a27=(a27/a52);
  a18=(a12*a27);
  a34=(a34+a18);
  a18=(a51*a27);
  a14=(a14-a18);
  a14=(a14/a50);
  a18=(a48*a14);
  a34=(a34+a18);
  a18=(a45*a27);
  a21=(a21-a18);
  a18=(a22*a14);
  a21=(a21-a18);
  a21=(a21/a44);
  a18=(a43*a21);
  a34=(a34+a18);
  a18=(a02*a27);
  a10=(a10-a18);
  a18=(a05*a14);
  a10=(a10-a18);
  a18=(a19*a21);
  a10=(a10-a18);
  a10=(a10/a09);
  a18=(a07*a10);
  a34=(a34+a18);
  a34=(a34/a30);
  a18=(a13*a34);
  a39=(a38*a27);
  a37=(a28*a14);
  a39=(a39+a37);
  a37=(a16*a21);
  a39=(a39+a37);
  a37=(a40*a10);
  a39=(a39+a37);
  a18=(a18-a39);
  a18=(a18/a23);
  a18=(a18*a03);
  a34=(a34*a53);
  a18=(a18-a34);
  a10=(a10*a15);
  a18=(a18+a10);
  a21=(a21*a08);
  a18=(a18+a21);
  a14=(a14*a17);
  a18=(a18+a14);
  a27=(a27*a46);
  a18=(a18+a27);
  if (res[0]!=0) res[0][4]=a18;
  a18=(((casadi_real)1.)/a23);
  a41=(a41/a52);
  a41=(a41/a52);
  a38=(a38*a41);
  a18=(a18-a38);
  a51=(a51*a41);
  a25=(a25-a51);
  a25=(a25/a50);
  a28=(a28*a25);
  a18=(a18-a28);
  a45=(a45*a41);
  a06=(a06-a45);
  a22=(a22*a25);
  a06=(a06-a22);
  a06=(a06/a44);
  a16=(a16*a06);
  a18=(a18-a16);
  a02=(a02*a41);
  a04=(a04-a02);
  a05=(a05*a25);
  a04=(a04-a05);
  a19=(a19*a06);
  a04=(a04-a19);
  a04=(a04/a09);
  a40=(a40*a04);
  a18=(a18-a40);
  a12=(a12*a41);
  a32=(a32-a12);
  a48=(a48*a25);
  a32=(a32-a48);
  a43=(a43*a06);
  a32=(a32-a43);
  a07=(a07*a04);
  a32=(a32-a07);
  a32=(a32/a30);
  a13=(a13*a32);
  a18=(a18-a13);
  a18=(a18/a23);
  a18=(a18*a03);
  a32=(a32*a53);
  a18=(a18+a32);
  a04=(a04*a15);
  a18=(a18+a04);
  a06=(a06*a08);
  a18=(a18+a06);
  a25=(a25*a17);
  a18=(a18+a25);
  a41=(a41*a46);
  a18=(a18+a41);
  if (res[0]!=0) res[0][5]=a18;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_fx_basic_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int puma560_fx_basic_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_fx_basic_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_fx_basic_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_fx_basic_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "fx";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_fx_basic_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_fx_basic_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



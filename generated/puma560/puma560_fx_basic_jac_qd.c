/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_fx_basic_jac_qd_ ## ID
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
#define casadi_s1 CASADI_PREFIX(s1)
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
CASADI_SYMBOL_EXPORT void puma560_fx_basic_jac_qd_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_fx_basic_jac_qd:(q[6],qd[6])->(dfx_dqd[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  a00=4.3180000000000002e-01;
  a01=arg[0]? arg[0][0] : 0;
  a02=NNOSC_M(sin)(a01);
  a03=arg[0]? arg[0][1] : 0;
  a04=NNOSC_M(cos)(a03);
  a05=(a02*a04);
  a01=NNOSC_M(cos)(a01);
  a06=2.2204460492503131e-16;
  a03=NNOSC_M(sin)(a03);
  a07=(a06*a03);
  a08=(a01*a07);
  a05=(a05+a08);
  a08=(a00*a05);
  a09=2.0299999999999999e-02;
  a10=arg[0]? arg[0][2] : 0;
  a11=NNOSC_M(cos)(a10);
  a12=(a05*a11);
  a13=(a06*a04);
  a14=(a01*a13);
  a15=4.9303806576313238e-32;
  a16=(a15*a03);
  a16=(a03+a16);
  a17=(a02*a16);
  a14=(a14-a17);
  a10=NNOSC_M(sin)(a10);
  a17=(a14*a10);
  a12=(a12+a17);
  a17=(a09*a12);
  a18=1.5004999999999999e-01;
  a19=(a18*a01);
  a17=(a17-a19);
  a17=(a08+a17);
  a14=(a14*a11);
  a19=(a05*a10);
  a14=(a14-a19);
  a19=(a06*a01);
  a19=(a14-a19);
  a20=(a00*a19);
  a20=(a17+a20);
  a21=casadi_sq(a20);
  a22=(a01*a04);
  a07=(a02*a07);
  a22=(a22-a07);
  a07=(a00*a22);
  a23=(a22*a11);
  a16=(a01*a16);
  a13=(a02*a13);
  a16=(a16+a13);
  a13=(a16*a10);
  a23=(a23-a13);
  a13=(a09*a23);
  a18=(a18*a02);
  a13=(a13+a18);
  a13=(a07+a13);
  a18=(a06*a02);
  a24=(a22*a10);
  a16=(a16*a11);
  a24=(a24+a16);
  a18=(a18-a24);
  a16=(a00*a18);
  a16=(a13+a16);
  a25=casadi_sq(a16);
  a21=(a21+a25);
  a25=1.;
  a21=(a21+a25);
  a21=NNOSC_M(sqrt)(a21);
  a25=(a20/a21);
  a26=6.7183000000000004e-01;
  a27=(a00*a03);
  a27=(a26+a27);
  a28=(a03*a11);
  a29=(a04*a10);
  a28=(a28+a29);
  a09=(a09*a28);
  a29=3.3317792969000945e-17;
  a09=(a09+a29);
  a09=(a27+a09);
  a04=(a04*a11);
  a03=(a03*a10);
  a04=(a04-a03);
  a03=(a04+a15);
  a00=(a00*a03);
  a00=(a09+a00);
  a10=arg[0]? arg[0][4] : 0;
  a11=NNOSC_M(cos)(a10);
  a29=(a18*a11);
  a30=arg[0]? arg[0][3] : 0;
  a31=NNOSC_M(sin)(a30);
  a32=(a15*a31);
  a32=(a31+a32);
  a33=(a23*a32);
  a30=NNOSC_M(cos)(a30);
  a34=(a06*a30);
  a35=(a24*a34);
  a36=(a02*a30);
  a35=(a35+a36);
  a33=(a33+a35);
  a35=(a06*a11);
  a36=(a33*a35);
  a29=(a29-a36);
  a23=(a23*a30);
  a36=(a06*a31);
  a24=(a24*a36);
  a37=(a02*a31);
  a24=(a24+a37);
  a23=(a23-a24);
  a10=NNOSC_M(sin)(a10);
  a15=(a15*a10);
  a10=(a10+a15);
  a23=(a23*a10);
  a29=(a29-a23);
  a23=(a06*a18);
  a33=(a33+a23);
  a23=(a06*a33);
  a29=(a29+a23);
  a23=(a00*a29);
  a15=(a04*a34);
  a24=(a06*a30);
  a15=(a15-a24);
  a24=(a28*a32);
  a15=(a15-a24);
  a24=(a15*a35);
  a37=(a03*a11);
  a24=(a24+a37);
  a28=(a28*a30);
  a04=(a04*a36);
  a37=(a06*a31);
  a04=(a04-a37);
  a28=(a28+a04);
  a28=(a28*a10);
  a24=(a24-a28);
  a28=(a06*a03);
  a28=(a28-a15);
  a15=(a06*a28);
  a24=(a24+a15);
  a15=(a16*a24);
  a23=(a23-a15);
  a15=(a00*a29);
  a04=(a16*a24);
  a15=(a15-a04);
  a23=(a23-a15);
  a15=(a16/a21);
  a04=(a23*a15);
  a37=(a20*a24);
  a34=(a14*a34);
  a38=(a01*a30);
  a34=(a34+a38);
  a32=(a12*a32);
  a34=(a34-a32);
  a35=(a34*a35);
  a11=(a19*a11);
  a35=(a35+a11);
  a12=(a12*a30);
  a14=(a14*a36);
  a31=(a01*a31);
  a14=(a14+a31);
  a12=(a12+a14);
  a12=(a12*a10);
  a35=(a35-a12);
  a12=(a06*a19);
  a12=(a12-a34);
  a34=(a06*a12);
  a35=(a35+a34);
  a34=(a00*a35);
  a37=(a37-a34);
  a34=(a20*a24);
  a10=(a00*a35);
  a34=(a34-a10);
  a37=(a37-a34);
  a34=(a37*a25);
  a04=(a04-a34);
  a34=(a24/a21);
  a04=(a04+a34);
  a34=(a04*a25);
  a37=(a37+a34);
  a34=(a26*a01);
  a10=(a06*a20);
  a14=(a00*a01);
  a10=(a10+a14);
  a34=(a34-a10);
  a26=(a26*a02);
  a10=(a00*a02);
  a14=(a06*a16);
  a10=(a10-a14);
  a26=(a26-a10);
  a10=(a26*a15);
  a14=(a34*a25);
  a10=(a10-a14);
  a14=(a06/a21);
  a10=(a10+a14);
  a14=(a10*a25);
  a34=(a34+a14);
  a14=casadi_sq(a34);
  a31=(a10*a15);
  a26=(a26-a31);
  a31=casadi_sq(a26);
  a14=(a14+a31);
  a31=(a16*a01);
  a36=(a20*a02);
  a31=(a31+a36);
  a36=casadi_sq(a31);
  a14=(a14+a36);
  a36=casadi_sq(a02);
  a14=(a14+a36);
  a36=casadi_sq(a01);
  a14=(a14+a36);
  a36=(a10/a21);
  a36=(a06-a36);
  a30=casadi_sq(a36);
  a14=(a14+a30);
  a14=NNOSC_M(sqrt)(a14);
  a34=(a34/a14);
  a30=(a37*a34);
  a11=(a04*a15);
  a23=(a23-a11);
  a26=(a26/a14);
  a11=(a23*a26);
  a30=(a30+a11);
  a11=(a16*a35);
  a32=(a20*a29);
  a11=(a11-a32);
  a32=(a16*a35);
  a38=(a20*a29);
  a32=(a32-a38);
  a11=(a11-a32);
  a31=(a31/a14);
  a32=(a11*a31);
  a30=(a30+a32);
  a32=(a02/a14);
  a38=(a29*a32);
  a30=(a30+a38);
  a38=(a01/a14);
  a39=(a35*a38);
  a30=(a30-a39);
  a39=(a04/a21);
  a24=(a24-a39);
  a36=(a36/a14);
  a39=(a24*a36);
  a30=(a30+a39);
  a39=(a30*a34);
  a37=(a37-a39);
  a39=9.5878860406628523e-17;
  a05=(a39*a05);
  a40=(a27*a01);
  a05=(a05+a40);
  a40=(a06*a20);
  a41=(a00*a01);
  a40=(a40+a41);
  a05=(a05-a40);
  a27=(a27*a02);
  a39=(a39*a22);
  a27=(a27-a39);
  a39=(a00*a02);
  a22=(a06*a16);
  a39=(a39-a22);
  a27=(a27-a39);
  a39=(a27*a15);
  a22=(a05*a25);
  a39=(a39-a22);
  a22=(a06/a21);
  a39=(a39+a22);
  a22=(a39*a25);
  a05=(a05+a22);
  a22=(a05*a34);
  a40=(a39*a15);
  a27=(a27-a40);
  a40=(a27*a26);
  a22=(a22+a40);
  a40=(a16*a01);
  a41=(a20*a02);
  a40=(a40+a41);
  a07=(a07*a01);
  a08=(a08*a02);
  a07=(a07+a08);
  a40=(a40-a07);
  a07=(a40*a31);
  a22=(a22+a07);
  a07=(a02*a32);
  a22=(a22+a07);
  a07=(a01*a38);
  a22=(a22+a07);
  a07=(a39/a21);
  a06=(a06-a07);
  a07=(a06*a36);
  a22=(a22+a07);
  a07=(a22*a34);
  a05=(a05-a07);
  a07=casadi_sq(a05);
  a08=(a22*a26);
  a27=(a27-a08);
  a08=casadi_sq(a27);
  a07=(a07+a08);
  a08=(a22*a31);
  a40=(a40-a08);
  a08=casadi_sq(a40);
  a07=(a07+a08);
  a08=(a22*a32);
  a02=(a02-a08);
  a08=casadi_sq(a02);
  a07=(a07+a08);
  a08=(a22*a38);
  a08=(a08-a01);
  a01=casadi_sq(a08);
  a07=(a07+a01);
  a01=(a22*a36);
  a06=(a06-a01);
  a01=casadi_sq(a06);
  a07=(a07+a01);
  a07=NNOSC_M(sqrt)(a07);
  a05=(a05/a07);
  a01=(a37*a05);
  a41=(a30*a26);
  a23=(a23-a41);
  a27=(a27/a07);
  a41=(a23*a27);
  a01=(a01+a41);
  a41=(a30*a31);
  a11=(a11-a41);
  a40=(a40/a07);
  a41=(a11*a40);
  a01=(a01+a41);
  a41=(a30*a32);
  a29=(a29-a41);
  a02=(a02/a07);
  a41=(a29*a02);
  a01=(a01+a41);
  a41=(a30*a38);
  a35=(a35+a41);
  a08=(a08/a07);
  a41=(a35*a08);
  a01=(a01+a41);
  a41=(a30*a36);
  a24=(a24-a41);
  a06=(a06/a07);
  a41=(a24*a06);
  a01=(a01+a41);
  a41=(a01*a05);
  a37=(a37-a41);
  a41=(a17*a03);
  a42=(a09*a19);
  a41=(a41-a42);
  a42=(a20*a03);
  a43=(a00*a19);
  a42=(a42-a43);
  a41=(a41-a42);
  a09=(a09*a18);
  a42=(a13*a03);
  a09=(a09-a42);
  a42=(a00*a18);
  a43=(a16*a03);
  a42=(a42-a43);
  a09=(a09-a42);
  a42=(a09*a15);
  a43=(a41*a25);
  a42=(a42-a43);
  a43=(a03/a21);
  a42=(a42+a43);
  a43=(a42*a25);
  a41=(a41+a43);
  a43=(a41*a34);
  a44=(a42*a15);
  a09=(a09-a44);
  a44=(a09*a26);
  a43=(a43+a44);
  a13=(a13*a19);
  a17=(a17*a18);
  a13=(a13-a17);
  a17=(a16*a19);
  a44=(a20*a18);
  a17=(a17-a44);
  a13=(a13-a17);
  a17=(a13*a31);
  a43=(a43+a17);
  a17=(a18*a32);
  a43=(a43+a17);
  a17=(a19*a38);
  a43=(a43-a17);
  a17=(a42/a21);
  a03=(a03-a17);
  a17=(a03*a36);
  a43=(a43+a17);
  a17=(a43*a34);
  a41=(a41-a17);
  a17=(a41*a05);
  a44=(a43*a26);
  a09=(a09-a44);
  a44=(a09*a27);
  a17=(a17+a44);
  a44=(a43*a31);
  a13=(a13-a44);
  a44=(a13*a40);
  a17=(a17+a44);
  a44=(a43*a32);
  a18=(a18-a44);
  a44=(a18*a02);
  a17=(a17+a44);
  a44=(a43*a38);
  a19=(a19+a44);
  a44=(a19*a08);
  a17=(a17+a44);
  a44=(a43*a36);
  a03=(a03-a44);
  a44=(a03*a06);
  a17=(a17+a44);
  a44=(a17*a05);
  a41=(a41-a44);
  a44=casadi_sq(a41);
  a45=(a17*a27);
  a09=(a09-a45);
  a45=casadi_sq(a09);
  a44=(a44+a45);
  a45=(a17*a40);
  a13=(a13-a45);
  a45=casadi_sq(a13);
  a44=(a44+a45);
  a45=(a17*a02);
  a18=(a18-a45);
  a45=casadi_sq(a18);
  a44=(a44+a45);
  a45=(a17*a08);
  a19=(a19-a45);
  a45=casadi_sq(a19);
  a44=(a44+a45);
  a45=(a17*a06);
  a03=(a03-a45);
  a45=casadi_sq(a03);
  a44=(a44+a45);
  a44=NNOSC_M(sqrt)(a44);
  a41=(a41/a44);
  a45=(a37*a41);
  a46=(a01*a27);
  a23=(a23-a46);
  a09=(a09/a44);
  a46=(a23*a09);
  a45=(a45+a46);
  a46=(a01*a40);
  a11=(a11-a46);
  a13=(a13/a44);
  a46=(a11*a13);
  a45=(a45+a46);
  a46=(a01*a02);
  a29=(a29-a46);
  a18=(a18/a44);
  a46=(a29*a18);
  a45=(a45+a46);
  a46=(a01*a08);
  a35=(a35-a46);
  a19=(a19/a44);
  a46=(a35*a19);
  a45=(a45+a46);
  a46=(a01*a06);
  a24=(a24-a46);
  a03=(a03/a44);
  a46=(a24*a03);
  a45=(a45+a46);
  a46=(a45*a41);
  a37=(a37-a46);
  a46=(a20*a28);
  a47=(a00*a12);
  a46=(a46-a47);
  a47=(a20*a28);
  a48=(a00*a12);
  a47=(a47-a48);
  a46=(a46-a47);
  a47=(a00*a33);
  a48=(a16*a28);
  a47=(a47-a48);
  a00=(a00*a33);
  a48=(a16*a28);
  a00=(a00-a48);
  a47=(a47-a00);
  a00=(a47*a15);
  a48=(a46*a25);
  a00=(a00-a48);
  a48=(a28/a21);
  a00=(a00+a48);
  a48=(a00*a25);
  a46=(a46+a48);
  a48=(a46*a34);
  a49=(a00*a15);
  a47=(a47-a49);
  a49=(a47*a26);
  a48=(a48+a49);
  a49=(a16*a12);
  a50=(a20*a33);
  a49=(a49-a50);
  a16=(a16*a12);
  a20=(a20*a33);
  a16=(a16-a20);
  a49=(a49-a16);
  a16=(a49*a31);
  a48=(a48+a16);
  a16=(a33*a32);
  a48=(a48+a16);
  a16=(a12*a38);
  a48=(a48-a16);
  a16=(a00/a21);
  a28=(a28-a16);
  a16=(a28*a36);
  a48=(a48+a16);
  a16=(a48*a34);
  a46=(a46-a16);
  a16=(a46*a05);
  a20=(a48*a26);
  a47=(a47-a20);
  a20=(a47*a27);
  a16=(a16+a20);
  a20=(a48*a31);
  a49=(a49-a20);
  a20=(a49*a40);
  a16=(a16+a20);
  a20=(a48*a32);
  a33=(a33-a20);
  a20=(a33*a02);
  a16=(a16+a20);
  a20=(a48*a38);
  a12=(a12+a20);
  a20=(a12*a08);
  a16=(a16+a20);
  a20=(a48*a36);
  a28=(a28-a20);
  a20=(a28*a06);
  a16=(a16+a20);
  a20=(a16*a05);
  a46=(a46-a20);
  a20=(a46*a41);
  a50=(a16*a27);
  a47=(a47-a50);
  a50=(a47*a09);
  a20=(a20+a50);
  a50=(a16*a40);
  a49=(a49-a50);
  a50=(a49*a13);
  a20=(a20+a50);
  a50=(a16*a02);
  a33=(a33-a50);
  a50=(a33*a18);
  a20=(a20+a50);
  a50=(a16*a08);
  a12=(a12-a50);
  a50=(a12*a19);
  a20=(a20+a50);
  a50=(a16*a06);
  a28=(a28-a50);
  a50=(a28*a03);
  a20=(a20+a50);
  a50=(a20*a41);
  a46=(a46-a50);
  a50=casadi_sq(a46);
  a51=(a20*a09);
  a47=(a47-a51);
  a51=casadi_sq(a47);
  a50=(a50+a51);
  a51=(a20*a13);
  a49=(a49-a51);
  a51=casadi_sq(a49);
  a50=(a50+a51);
  a51=(a20*a18);
  a33=(a33-a51);
  a51=casadi_sq(a33);
  a50=(a50+a51);
  a51=(a20*a19);
  a12=(a12-a51);
  a51=casadi_sq(a12);
  a50=(a50+a51);
  a51=(a20*a03);
  a28=(a28-a51);
  a51=casadi_sq(a28);
  a50=(a50+a51);
  a50=NNOSC_M(sqrt)(a50);
  a46=(a46/a50);
  a51=(a37*a46);
  a52=(a45*a09);
  a23=(a23-a52);
  a47=(a47/a50);
  a52=(a23*a47);
  a51=(a51+a52);
  a52=(a45*a13);
  a11=(a11-a52);
  a49=(a49/a50);
  a52=(a11*a49);
  a51=(a51+a52);
  a52=(a45*a18);
  a29=(a29-a52);
  a33=(a33/a50);
  a52=(a29*a33);
  a51=(a51+a52);
  a52=(a45*a19);
  a35=(a35-a52);
  a12=(a12/a50);
  a52=(a35*a12);
  a51=(a51+a52);
  a52=(a45*a03);
  a24=(a24-a52);
  a28=(a28/a50);
  a52=(a24*a28);
  a51=(a51+a52);
  a52=(a51*a46);
  a37=(a37-a52);
  a52=casadi_sq(a37);
  a53=(a51*a47);
  a23=(a23-a53);
  a53=casadi_sq(a23);
  a52=(a52+a53);
  a53=(a51*a49);
  a11=(a11-a53);
  a53=casadi_sq(a11);
  a52=(a52+a53);
  a53=(a51*a33);
  a29=(a29-a53);
  a53=casadi_sq(a29);
  a52=(a52+a53);
  a53=(a51*a12);
  a35=(a35-a53);
  a53=casadi_sq(a35);
  a52=(a52+a53);
  a53=(a51*a28);
  a24=(a24-a53);
  a53=casadi_sq(a24);
  a52=(a52+a53);
  a52=NNOSC_M(sqrt)(a52);
  a37=(a37/a52);
  a37=(a37/a52);
  a53=(a04*a37);
  a25=(a25+a53);
  a53=(a51*a37);
  a46=(a46-a53);
  a46=(a46/a50);
  a53=(a00*a46);
  a25=(a25+a53);
  a53=(a45*a37);
  a41=(a41-a53);
  a53=(a20*a46);
  a41=(a41-a53);
  a41=(a41/a44);
  a53=(a42*a41);
  a25=(a25+a53);
  a53=(a01*a37);
  a05=(a05-a53);
  a53=(a16*a46);
  a05=(a05-a53);
  a53=(a17*a41);
  a05=(a05-a53);
  a05=(a05/a07);
  a53=(a39*a05);
  a25=(a25+a53);
  a53=(a30*a37);
  a34=(a34-a53);
  a53=(a48*a46);
  a34=(a34-a53);
  a53=(a43*a41);
  a34=(a34-a53);
  a53=(a22*a05);
  a34=(a34-a53);
  a34=(a34/a14);
  a53=(a10*a34);
  a25=(a25+a53);
  a25=(a25/a21);
  a53=5.8018217679507993e+00;
  a54=arg[1]? arg[1][0] : 0;
  a55=casadi_sign(a54);
  a56=1.2991803250000002e+01;
  a57=-3.9999999999999994e+02;
  a58=casadi_sq(a54);
  a58=(a57*a58);
  a58=NNOSC_M(exp)(a58);
  a59=-7.9999999999999989e+02;
  a54=(a59*a54);
  a58=(a58*a54);
  a56=(a56*a58);
  a55=(a55*a56);
  a53=(a53+a55);
  a25=(a25*a53);
  a25=(-a25);
  if (res[0]!=0) res[0][0]=a25;
  a23=(a23/a52);
  a23=(a23/a52);
  a25=(a04*a23);
  a15=(a15-a25);
  a25=(a51*a23);
  a47=(a47-a25);
  a47=(a47/a50);
  a25=(a00*a47);
  a15=(a15-a25);
  a25=(a45*a23);
  a09=(a09-a25);
  a25=(a20*a47);
  a09=(a09-a25);
  a09=(a09/a44);
  a25=(a42*a09);
  a15=(a15-a25);
  a25=(a01*a23);
  a27=(a27-a25);
  a25=(a16*a47);
  a27=(a27-a25);
  a25=(a17*a09);
  a27=(a27-a25);
  a27=(a27/a07);
  a25=(a39*a27);
  a15=(a15-a25);
  a25=(a30*a23);
  a26=(a26-a25);
  a25=(a48*a47);
  a26=(a26-a25);
  a25=(a43*a09);
  a26=(a26-a25);
  a25=(a22*a27);
  a26=(a26-a25);
  a26=(a26/a14);
  a25=(a10*a26);
  a15=(a15-a25);
  a15=(a15/a21);
  a15=(a15*a53);
  if (res[0]!=0) res[0][1]=a15;
  a11=(a11/a52);
  a11=(a11/a52);
  a15=(a04*a11);
  a25=(a51*a11);
  a49=(a49-a25);
  a49=(a49/a50);
  a25=(a00*a49);
  a15=(a15+a25);
  a25=(a45*a11);
  a13=(a13-a25);
  a25=(a20*a49);
  a13=(a13-a25);
  a13=(a13/a44);
  a25=(a42*a13);
  a15=(a15+a25);
  a25=(a01*a11);
  a40=(a40-a25);
  a25=(a16*a49);
  a40=(a40-a25);
  a25=(a17*a13);
  a40=(a40-a25);
  a40=(a40/a07);
  a25=(a39*a40);
  a15=(a15+a25);
  a25=(a30*a11);
  a31=(a31-a25);
  a25=(a48*a49);
  a31=(a31-a25);
  a25=(a43*a13);
  a31=(a31-a25);
  a25=(a22*a40);
  a31=(a31-a25);
  a31=(a31/a14);
  a25=(a10*a31);
  a15=(a15+a25);
  a15=(a15/a21);
  a15=(a15*a53);
  a15=(-a15);
  if (res[0]!=0) res[0][2]=a15;
  a29=(a29/a52);
  a29=(a29/a52);
  a15=(a04*a29);
  a25=(a51*a29);
  a33=(a33-a25);
  a33=(a33/a50);
  a25=(a00*a33);
  a15=(a15+a25);
  a25=(a45*a29);
  a18=(a18-a25);
  a25=(a20*a33);
  a18=(a18-a25);
  a18=(a18/a44);
  a25=(a42*a18);
  a15=(a15+a25);
  a25=(a01*a29);
  a02=(a02-a25);
  a25=(a16*a33);
  a02=(a02-a25);
  a25=(a17*a18);
  a02=(a02-a25);
  a02=(a02/a07);
  a25=(a39*a02);
  a15=(a15+a25);
  a25=(a30*a29);
  a32=(a32-a25);
  a25=(a48*a33);
  a32=(a32-a25);
  a25=(a43*a18);
  a32=(a32-a25);
  a25=(a22*a02);
  a32=(a32-a25);
  a32=(a32/a14);
  a25=(a10*a32);
  a15=(a15+a25);
  a15=(a15/a21);
  a15=(a15*a53);
  a15=(-a15);
  if (res[0]!=0) res[0][3]=a15;
  a35=(a35/a52);
  a35=(a35/a52);
  a15=(a30*a35);
  a38=(a38+a15);
  a15=(a51*a35);
  a12=(a12-a15);
  a12=(a12/a50);
  a15=(a48*a12);
  a38=(a38+a15);
  a15=(a45*a35);
  a19=(a19-a15);
  a15=(a20*a12);
  a19=(a19-a15);
  a19=(a19/a44);
  a15=(a43*a19);
  a38=(a38+a15);
  a15=(a01*a35);
  a08=(a08-a15);
  a15=(a16*a12);
  a08=(a08-a15);
  a15=(a17*a19);
  a08=(a08-a15);
  a08=(a08/a07);
  a15=(a22*a08);
  a38=(a38+a15);
  a38=(a38/a14);
  a15=(a10*a38);
  a25=(a04*a35);
  a55=(a00*a12);
  a25=(a25+a55);
  a55=(a42*a19);
  a25=(a25+a55);
  a55=(a39*a08);
  a25=(a25+a55);
  a15=(a15-a25);
  a15=(a15/a21);
  a15=(a15*a53);
  if (res[0]!=0) res[0][4]=a15;
  a15=(((casadi_real)1.)/a21);
  a24=(a24/a52);
  a24=(a24/a52);
  a04=(a04*a24);
  a15=(a15-a04);
  a51=(a51*a24);
  a28=(a28-a51);
  a28=(a28/a50);
  a00=(a00*a28);
  a15=(a15-a00);
  a45=(a45*a24);
  a03=(a03-a45);
  a20=(a20*a28);
  a03=(a03-a20);
  a03=(a03/a44);
  a42=(a42*a03);
  a15=(a15-a42);
  a01=(a01*a24);
  a06=(a06-a01);
  a16=(a16*a28);
  a06=(a06-a16);
  a17=(a17*a03);
  a06=(a06-a17);
  a06=(a06/a07);
  a39=(a39*a06);
  a15=(a15-a39);
  a30=(a30*a24);
  a36=(a36-a30);
  a48=(a48*a28);
  a36=(a36-a48);
  a43=(a43*a03);
  a36=(a36-a43);
  a22=(a22*a06);
  a36=(a36-a22);
  a36=(a36/a14);
  a10=(a10*a36);
  a15=(a15-a10);
  a15=(a15/a21);
  a15=(a15*a53);
  if (res[0]!=0) res[0][5]=a15;
  a15=9.4968686418249995e+00;
  a53=arg[1]? arg[1][1] : 0;
  a21=casadi_sign(a53);
  a10=5.3098887499999998e+00;
  a14=casadi_sq(a53);
  a14=(a57*a14);
  a14=NNOSC_M(exp)(a14);
  a53=(a59*a53);
  a14=(a14*a53);
  a10=(a10*a14);
  a21=(a21*a10);
  a15=(a15+a21);
  a34=(a34*a15);
  if (res[0]!=0) res[0][6]=a34;
  a26=(a26*a15);
  if (res[0]!=0) res[0][7]=a26;
  a31=(a31*a15);
  if (res[0]!=0) res[0][8]=a31;
  a32=(a32*a15);
  if (res[0]!=0) res[0][9]=a32;
  a38=(a38*a15);
  a38=(-a38);
  if (res[0]!=0) res[0][10]=a38;
  a36=(a36*a15);
  if (res[0]!=0) res[0][11]=a36;
  a36=3.9804259903721997e+00;
  a15=arg[1]? arg[1][2] : 0;
  a38=casadi_sign(a15);
  a32=3.1820982750000000e+00;
  a31=casadi_sq(a15);
  a31=(a57*a31);
  a31=NNOSC_M(exp)(a31);
  a15=(a59*a15);
  a31=(a31*a15);
  a32=(a32*a31);
  a38=(a38*a32);
  a36=(a36+a38);
  a05=(a05*a36);
  if (res[0]!=0) res[0][12]=a05;
  a27=(a27*a36);
  if (res[0]!=0) res[0][13]=a27;
  a40=(a40*a36);
  if (res[0]!=0) res[0][14]=a40;
  a02=(a02*a36);
  if (res[0]!=0) res[0][15]=a02;
  a08=(a08*a36);
  if (res[0]!=0) res[0][16]=a08;
  a06=(a06*a36);
  if (res[0]!=0) res[0][17]=a06;
  a06=4.1164522969715200e-01;
  a36=arg[1]? arg[1][3] : 0;
  a08=casadi_sign(a36);
  a02=5.3415570999999995e-01;
  a40=casadi_sq(a36);
  a40=(a57*a40);
  a40=NNOSC_M(exp)(a40);
  a36=(a59*a36);
  a40=(a40*a36);
  a02=(a02*a40);
  a08=(a08*a02);
  a06=(a06+a08);
  a41=(a41*a06);
  if (res[0]!=0) res[0][18]=a41;
  a09=(a09*a06);
  if (res[0]!=0) res[0][19]=a09;
  a13=(a13*a06);
  if (res[0]!=0) res[0][20]=a13;
  a18=(a18*a06);
  if (res[0]!=0) res[0][21]=a18;
  a19=(a19*a06);
  if (res[0]!=0) res[0][22]=a19;
  a03=(a03*a06);
  if (res[0]!=0) res[0][23]=a03;
  a03=4.2728302093539999e-01;
  a06=arg[1]? arg[1][4] : 0;
  a19=casadi_sign(a06);
  a18=4.2722262000000000e-01;
  a13=casadi_sq(a06);
  a13=(a57*a13);
  a13=NNOSC_M(exp)(a13);
  a06=(a59*a06);
  a13=(a13*a06);
  a18=(a18*a13);
  a19=(a19*a18);
  a03=(a03+a19);
  a46=(a46*a03);
  if (res[0]!=0) res[0][24]=a46;
  a47=(a47*a03);
  if (res[0]!=0) res[0][25]=a47;
  a49=(a49*a03);
  if (res[0]!=0) res[0][26]=a49;
  a33=(a33*a03);
  if (res[0]!=0) res[0][27]=a33;
  a12=(a12*a03);
  if (res[0]!=0) res[0][28]=a12;
  a28=(a28*a03);
  if (res[0]!=0) res[0][29]=a28;
  a28=2.1582325327320001e-01;
  a03=arg[1]? arg[1][5] : 0;
  a12=casadi_sign(a03);
  a33=2.7721989000000002e-01;
  a49=casadi_sq(a03);
  a57=(a57*a49);
  a57=NNOSC_M(exp)(a57);
  a59=(a59*a03);
  a57=(a57*a59);
  a33=(a33*a57);
  a12=(a12*a33);
  a28=(a28+a12);
  a37=(a37*a28);
  if (res[0]!=0) res[0][30]=a37;
  a23=(a23*a28);
  if (res[0]!=0) res[0][31]=a23;
  a11=(a11*a28);
  if (res[0]!=0) res[0][32]=a11;
  a29=(a29*a28);
  if (res[0]!=0) res[0][33]=a29;
  a35=(a35*a28);
  if (res[0]!=0) res[0][34]=a35;
  a24=(a24*a28);
  if (res[0]!=0) res[0][35]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_jac_qd_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_jac_qd_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_fx_basic_jac_qd_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_fx_basic_jac_qd_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int puma560_fx_basic_jac_qd_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_fx_basic_jac_qd_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_fx_basic_jac_qd_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_fx_basic_jac_qd_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "dfx_dqd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_fx_basic_jac_qd_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_fx_basic_jac_qd_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_fx_basic_jac_qd_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



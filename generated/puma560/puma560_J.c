/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_J_ ## ID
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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void puma560_J_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_J_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_J_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_J:(q[6])->(J[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76;
  a00=1.5004999999999999e-01;
  a01=arg[0]? arg[0][0] : 0;
  a02=NNOSC_M(cos)(a01);
  a03=(a00*a02);
  a04=2.0299999999999999e-02;
  a05=arg[0]? arg[0][2] : 0;
  a06=NNOSC_M(cos)(a05);
  a07=arg[0]? arg[0][1] : 0;
  a08=NNOSC_M(cos)(a07);
  a09=NNOSC_M(sin)(a01);
  a10=(a08*a09);
  a11=2.2204460492503131e-16;
  a12=NNOSC_M(sin)(a07);
  a13=(a11*a12);
  a14=(a13*a02);
  a10=(a10+a14);
  a14=(a06*a10);
  a15=NNOSC_M(sin)(a05);
  a16=(a11*a08);
  a17=(a16*a02);
  a18=4.9303806576313238e-32;
  a19=(a18*a12);
  a19=(a12+a19);
  a20=(a19*a09);
  a17=(a17-a20);
  a20=(a15*a17);
  a14=(a14+a20);
  a20=(a04*a14);
  a03=(a03-a20);
  a20=4.3180000000000002e-01;
  a21=(a20*a10);
  a03=(a03-a21);
  a21=(a11*a02);
  a17=(a06*a17);
  a10=(a15*a10);
  a17=(a17-a10);
  a21=(a21-a17);
  a10=(a20*a21);
  a03=(a03+a10);
  if (res[0]!=0) res[0][0]=a03;
  a03=(a08*a02);
  a10=(a13*a09);
  a03=(a03-a10);
  a10=(a20*a03);
  a22=(a06*a03);
  a23=(a16*a09);
  a24=(a19*a02);
  a23=(a23+a24);
  a24=(a15*a23);
  a22=(a22-a24);
  a24=(a04*a22);
  a00=(a00*a09);
  a24=(a24+a00);
  a10=(a10+a24);
  a24=(a11*a09);
  a23=(a06*a23);
  a03=(a15*a03);
  a23=(a23+a03);
  a24=(a24-a23);
  a03=(a20*a24);
  a10=(a10+a03);
  if (res[0]!=0) res[0][1]=a10;
  a10=0.;
  if (res[0]!=0) res[0][2]=a10;
  a03=NNOSC_M(sin)(a01);
  a00=(a11*a03);
  a01=NNOSC_M(cos)(a01);
  a25=(a01*a08);
  a26=(a03*a13);
  a25=(a25-a26);
  a26=(a25*a15);
  a27=(a01*a19);
  a28=(a03*a16);
  a27=(a27+a28);
  a28=(a27*a06);
  a26=(a26+a28);
  a00=(a00-a26);
  a28=arg[0]? arg[0][4] : 0;
  a29=NNOSC_M(cos)(a28);
  a30=(a00*a29);
  a31=(a25*a06);
  a32=(a27*a15);
  a31=(a31-a32);
  a32=arg[0]? arg[0][3] : 0;
  a33=NNOSC_M(sin)(a32);
  a34=(a18*a33);
  a34=(a33+a34);
  a35=(a31*a34);
  a36=NNOSC_M(cos)(a32);
  a37=(a11*a36);
  a38=(a26*a37);
  a39=(a03*a36);
  a38=(a38+a39);
  a35=(a35+a38);
  a38=(a11*a29);
  a39=(a35*a38);
  a30=(a30-a39);
  a39=(a31*a36);
  a40=(a11*a33);
  a41=(a26*a40);
  a42=(a03*a33);
  a41=(a41+a42);
  a39=(a39-a41);
  a41=NNOSC_M(sin)(a28);
  a42=(a18*a41);
  a42=(a41+a42);
  a43=(a39*a42);
  a30=(a30-a43);
  a43=(a11*a00);
  a43=(a35+a43);
  a44=(a11*a43);
  a44=(a30+a44);
  a45=arg[0]? arg[0][5] : 0;
  a46=NNOSC_M(cos)(a45);
  a47=(a11*a46);
  a48=(a30*a47);
  a49=(a43*a46);
  a48=(a48-a49);
  a49=(a39*a29);
  a50=(a00*a41);
  a51=(a11*a41);
  a52=(a35*a51);
  a50=(a50-a52);
  a49=(a49+a50);
  a50=NNOSC_M(sin)(a45);
  a52=(a18*a50);
  a52=(a50+a52);
  a53=(a49*a52);
  a48=(a48-a53);
  a53=casadi_sq(a48);
  a54=casadi_sq(a44);
  a53=(a53+a54);
  a54=(a44/a53);
  a55=(a29*a21);
  a56=(a37*a17);
  a57=(a36*a02);
  a56=(a56+a57);
  a57=(a34*a14);
  a56=(a56-a57);
  a57=(a38*a56);
  a55=(a55-a57);
  a14=(a36*a14);
  a17=(a40*a17);
  a02=(a33*a02);
  a17=(a17+a02);
  a14=(a14+a17);
  a17=(a42*a14);
  a55=(a55+a17);
  a17=(a47*a55);
  a02=(a11*a21);
  a02=(a56+a02);
  a57=(a46*a02);
  a17=(a17-a57);
  a21=(a41*a21);
  a56=(a51*a56);
  a21=(a21-a56);
  a14=(a29*a14);
  a21=(a21-a14);
  a14=(a52*a21);
  a17=(a17-a14);
  a14=(a54*a17);
  a53=(a48/a53);
  a56=(a11*a02);
  a56=(a55+a56);
  a57=(a53*a56);
  a14=(a14-a57);
  if (res[0]!=0) res[0][3]=a14;
  a14=(a49*a46);
  a57=(a11*a50);
  a58=(a30*a57);
  a59=(a43*a50);
  a58=(a58-a59);
  a14=(a14+a58);
  a58=casadi_sq(a14);
  a59=casadi_sq(a48);
  a60=casadi_sq(a44);
  a59=(a59+a60);
  a58=(a58+a59);
  a14=(a14/a58);
  a48=(((casadi_real)2.)*a48);
  a17=(a48*a17);
  a44=(((casadi_real)2.)*a44);
  a56=(a44*a56);
  a17=(a17+a56);
  a59=NNOSC_M(sqrt)(a59);
  a56=(((casadi_real)2.)*a59);
  a17=(a17/a56);
  a17=(a14*a17);
  a59=(a59/a58);
  a21=(a46*a21);
  a55=(a57*a55);
  a02=(a50*a02);
  a55=(a55-a02);
  a21=(a21+a55);
  a21=(a59*a21);
  a17=(a17-a21);
  if (res[0]!=0) res[0][4]=a17;
  a17=(a12*a06);
  a21=(a08*a15);
  a17=(a17+a21);
  a21=(a17*a36);
  a55=(a08*a06);
  a02=(a12*a15);
  a55=(a55-a02);
  a02=(a55*a40);
  a58=(a11*a33);
  a02=(a02-a58);
  a21=(a21+a02);
  a02=(a21*a29);
  a58=(a55*a37);
  a60=(a11*a36);
  a58=(a58-a60);
  a60=(a17*a34);
  a58=(a58-a60);
  a60=(a58*a51);
  a61=(a55+a18);
  a62=(a61*a41);
  a60=(a60+a62);
  a02=(a02+a60);
  a60=(a02*a46);
  a62=(a58*a38);
  a63=(a61*a29);
  a62=(a62+a63);
  a63=(a21*a42);
  a62=(a62-a63);
  a63=(a62*a57);
  a64=(a11*a61);
  a64=(a64-a58);
  a65=(a64*a50);
  a63=(a63-a65);
  a60=(a60+a63);
  a63=(a03*a08);
  a13=(a01*a13);
  a63=(a63+a13);
  a13=(a63*a06);
  a16=(a01*a16);
  a19=(a03*a19);
  a16=(a16-a19);
  a19=(a16*a15);
  a13=(a13+a19);
  a19=(a13*a36);
  a65=(a16*a06);
  a66=(a63*a15);
  a65=(a65-a66);
  a66=(a65*a40);
  a67=(a01*a33);
  a66=(a66+a67);
  a19=(a19+a66);
  a66=(a19*a29);
  a67=(a65*a37);
  a68=(a01*a36);
  a67=(a67+a68);
  a68=(a13*a34);
  a67=(a67-a68);
  a68=(a67*a51);
  a69=(a11*a01);
  a69=(a65-a69);
  a70=(a69*a41);
  a68=(a68+a70);
  a66=(a66+a68);
  a68=(a66*a46);
  a70=(a67*a38);
  a71=(a69*a29);
  a70=(a70+a71);
  a71=(a19*a42);
  a70=(a70-a71);
  a71=(a70*a57);
  a72=(a11*a69);
  a72=(a72-a67);
  a73=(a72*a50);
  a71=(a71-a73);
  a68=(a68+a71);
  a71=casadi_sq(a68);
  a73=casadi_sq(a60);
  a71=(a71+a73);
  a60=(a60/a71);
  a73=(a36*a22);
  a74=(a40*a23);
  a33=(a33*a09);
  a74=(a74+a33);
  a73=(a73-a74);
  a74=(a29*a73);
  a33=(a41*a24);
  a23=(a37*a23);
  a09=(a36*a09);
  a23=(a23+a09);
  a22=(a34*a22);
  a23=(a23+a22);
  a22=(a51*a23);
  a33=(a33-a22);
  a74=(a74+a33);
  a74=(a46*a74);
  a33=(a29*a24);
  a22=(a38*a23);
  a33=(a33-a22);
  a73=(a42*a73);
  a33=(a33-a73);
  a33=(a57*a33);
  a24=(a11*a24);
  a24=(a24+a23);
  a24=(a50*a24);
  a33=(a33-a24);
  a74=(a74+a33);
  a74=(a60*a74);
  a74=(-a74);
  if (res[0]!=0) res[0][5]=a74;
  a74=NNOSC_M(sin)(a07);
  a33=(a01*a74);
  a07=NNOSC_M(cos)(a07);
  a24=(a11*a07);
  a23=(a03*a24);
  a33=(a33+a23);
  a23=(a20*a33);
  a73=(a06*a33);
  a22=(a18*a07);
  a22=(a07+a22);
  a09=(a01*a22);
  a75=(a11*a74);
  a76=(a03*a75);
  a09=(a09-a76);
  a76=(a15*a09);
  a73=(a73+a76);
  a76=(a04*a73);
  a23=(a23+a76);
  a09=(a06*a09);
  a33=(a15*a33);
  a09=(a09-a33);
  a33=(a20*a09);
  a23=(a23+a33);
  a23=(-a23);
  if (res[0]!=0) res[0][6]=a23;
  a24=(a01*a24);
  a23=(a03*a74);
  a24=(a24-a23);
  a23=(a20*a24);
  a33=(a06*a24);
  a75=(a01*a75);
  a22=(a03*a22);
  a75=(a75+a22);
  a22=(a15*a75);
  a33=(a33-a22);
  a22=(a04*a33);
  a23=(a23+a22);
  a75=(a06*a75);
  a24=(a15*a24);
  a75=(a75+a24);
  a24=(a20*a75);
  a23=(a23-a24);
  if (res[0]!=0) res[0][7]=a23;
  a23=(a20*a07);
  a24=(a06*a07);
  a22=(a15*a74);
  a24=(a24-a22);
  a22=(a04*a24);
  a23=(a23+a22);
  a06=(a06*a74);
  a15=(a15*a07);
  a06=(a06+a15);
  a15=(a20*a06);
  a23=(a23-a15);
  if (res[0]!=0) res[0][8]=a23;
  a23=(a36*a73);
  a15=(a40*a09);
  a23=(a23+a15);
  a15=(a42*a23);
  a07=(a29*a09);
  a74=(a37*a09);
  a73=(a34*a73);
  a74=(a74-a73);
  a73=(a38*a74);
  a07=(a07+a73);
  a15=(a15-a07);
  a07=(a47*a15);
  a73=(a11*a09);
  a73=(a74-a73);
  a22=(a46*a73);
  a07=(a07-a22);
  a23=(a29*a23);
  a09=(a41*a09);
  a74=(a51*a74);
  a09=(a09+a74);
  a23=(a23+a09);
  a09=(a52*a23);
  a07=(a07+a09);
  a09=(a54*a07);
  a74=(a11*a73);
  a74=(a15+a74);
  a22=(a53*a74);
  a09=(a09-a22);
  if (res[0]!=0) res[0][9]=a09;
  a07=(a48*a07);
  a74=(a44*a74);
  a07=(a07+a74);
  a07=(a07/a56);
  a07=(a14*a07);
  a15=(a57*a15);
  a73=(a50*a73);
  a15=(a15-a73);
  a23=(a46*a23);
  a15=(a15-a23);
  a15=(a59*a15);
  a07=(a07-a15);
  if (res[0]!=0) res[0][10]=a07;
  a68=(a68/a71);
  a71=(a36*a24);
  a07=(a40*a06);
  a71=(a71-a07);
  a07=(a29*a71);
  a15=(a37*a06);
  a24=(a34*a24);
  a15=(a15+a24);
  a24=(a51*a15);
  a23=(a41*a06);
  a24=(a24+a23);
  a07=(a07-a24);
  a07=(a46*a07);
  a24=(a38*a15);
  a23=(a29*a06);
  a24=(a24+a23);
  a71=(a42*a71);
  a24=(a24+a71);
  a24=(a57*a24);
  a06=(a11*a06);
  a15=(a15-a06);
  a15=(a50*a15);
  a24=(a24+a15);
  a07=(a07-a24);
  a07=(a68*a07);
  a24=(a36*a33);
  a15=(a40*a75);
  a24=(a24-a15);
  a15=(a29*a24);
  a06=(a37*a75);
  a33=(a34*a33);
  a06=(a06+a33);
  a33=(a51*a06);
  a71=(a41*a75);
  a33=(a33+a71);
  a15=(a15-a33);
  a15=(a46*a15);
  a33=(a38*a06);
  a71=(a29*a75);
  a33=(a33+a71);
  a24=(a42*a24);
  a33=(a33+a24);
  a33=(a57*a33);
  a75=(a11*a75);
  a06=(a06-a75);
  a06=(a50*a06);
  a33=(a33+a06);
  a15=(a15-a33);
  a15=(a60*a15);
  a07=(a07-a15);
  if (res[0]!=0) res[0][11]=a07;
  a07=NNOSC_M(sin)(a05);
  a15=(a25*a07);
  a05=NNOSC_M(cos)(a05);
  a33=(a27*a05);
  a15=(a15+a33);
  a33=(a04*a15);
  a25=(a25*a05);
  a27=(a27*a07);
  a25=(a25-a27);
  a27=(a20*a25);
  a33=(a33+a27);
  a33=(-a33);
  if (res[0]!=0) res[0][12]=a33;
  a33=(a16*a05);
  a27=(a63*a07);
  a33=(a33-a27);
  a27=(a04*a33);
  a16=(a16*a07);
  a63=(a63*a05);
  a16=(a16+a63);
  a63=(a20*a16);
  a27=(a27-a63);
  if (res[0]!=0) res[0][13]=a27;
  a27=(a08*a05);
  a63=(a12*a07);
  a27=(a27-a63);
  a04=(a04*a27);
  a08=(a08*a07);
  a12=(a12*a05);
  a08=(a08+a12);
  a20=(a20*a08);
  a04=(a04-a20);
  if (res[0]!=0) res[0][14]=a04;
  a04=(a36*a15);
  a20=(a40*a25);
  a04=(a04+a20);
  a20=(a42*a04);
  a12=(a29*a25);
  a05=(a37*a25);
  a15=(a34*a15);
  a05=(a05-a15);
  a15=(a38*a05);
  a12=(a12+a15);
  a20=(a20-a12);
  a12=(a47*a20);
  a15=(a11*a25);
  a15=(a05-a15);
  a07=(a46*a15);
  a12=(a12-a07);
  a04=(a29*a04);
  a25=(a41*a25);
  a05=(a51*a05);
  a25=(a25+a05);
  a04=(a04+a25);
  a25=(a52*a04);
  a12=(a12+a25);
  a25=(a54*a12);
  a05=(a11*a15);
  a05=(a20+a05);
  a07=(a53*a05);
  a25=(a25-a07);
  if (res[0]!=0) res[0][15]=a25;
  a12=(a48*a12);
  a05=(a44*a05);
  a12=(a12+a05);
  a12=(a12/a56);
  a12=(a14*a12);
  a20=(a57*a20);
  a15=(a50*a15);
  a20=(a20-a15);
  a04=(a46*a04);
  a20=(a20-a04);
  a20=(a59*a20);
  a12=(a12-a20);
  if (res[0]!=0) res[0][16]=a12;
  a12=(a36*a27);
  a20=(a40*a08);
  a12=(a12-a20);
  a20=(a29*a12);
  a04=(a37*a08);
  a27=(a34*a27);
  a04=(a04+a27);
  a27=(a51*a04);
  a15=(a41*a08);
  a27=(a27+a15);
  a20=(a20-a27);
  a20=(a46*a20);
  a27=(a38*a04);
  a15=(a29*a08);
  a27=(a27+a15);
  a12=(a42*a12);
  a27=(a27+a12);
  a27=(a57*a27);
  a08=(a11*a08);
  a04=(a04-a08);
  a04=(a50*a04);
  a27=(a27+a04);
  a20=(a20-a27);
  a20=(a68*a20);
  a36=(a36*a33);
  a40=(a40*a16);
  a36=(a36-a40);
  a40=(a29*a36);
  a37=(a37*a16);
  a34=(a34*a33);
  a37=(a37+a34);
  a34=(a51*a37);
  a41=(a41*a16);
  a34=(a34+a41);
  a40=(a40-a34);
  a40=(a46*a40);
  a34=(a38*a37);
  a41=(a29*a16);
  a34=(a34+a41);
  a36=(a42*a36);
  a34=(a34+a36);
  a34=(a57*a34);
  a16=(a11*a16);
  a37=(a37-a16);
  a37=(a50*a37);
  a34=(a34+a37);
  a40=(a40-a34);
  a40=(a60*a40);
  a20=(a20-a40);
  if (res[0]!=0) res[0][17]=a20;
  if (res[0]!=0) res[0][18]=a10;
  if (res[0]!=0) res[0][19]=a10;
  if (res[0]!=0) res[0][20]=a10;
  a20=NNOSC_M(sin)(a32);
  a40=(a31*a20);
  a32=NNOSC_M(cos)(a32);
  a34=(a11*a32);
  a37=(a26*a34);
  a16=(a03*a32);
  a37=(a37+a16);
  a40=(a40+a37);
  a37=(a42*a40);
  a16=(a18*a32);
  a16=(a32+a16);
  a31=(a31*a16);
  a36=(a11*a20);
  a26=(a26*a36);
  a03=(a03*a20);
  a26=(a26+a03);
  a31=(a31-a26);
  a26=(a38*a31);
  a37=(a37-a26);
  a26=(a47*a37);
  a03=(a46*a31);
  a26=(a26-a03);
  a40=(a29*a40);
  a03=(a51*a31);
  a40=(a40+a03);
  a03=(a52*a40);
  a26=(a26+a03);
  a03=(a54*a26);
  a41=(a11*a31);
  a41=(a37+a41);
  a33=(a53*a41);
  a03=(a03-a33);
  if (res[0]!=0) res[0][21]=a03;
  a26=(a48*a26);
  a41=(a44*a41);
  a26=(a26+a41);
  a26=(a26/a56);
  a26=(a14*a26);
  a37=(a57*a37);
  a31=(a50*a31);
  a37=(a37-a31);
  a40=(a46*a40);
  a37=(a37-a40);
  a37=(a59*a37);
  a26=(a26-a37);
  if (res[0]!=0) res[0][22]=a26;
  a26=(a55*a34);
  a37=(a11*a32);
  a26=(a26-a37);
  a37=(a17*a20);
  a26=(a26-a37);
  a37=(a29*a26);
  a40=(a11*a20);
  a55=(a55*a36);
  a40=(a40-a55);
  a17=(a17*a16);
  a40=(a40-a17);
  a17=(a51*a40);
  a37=(a37+a17);
  a37=(a46*a37);
  a17=(a38*a40);
  a26=(a42*a26);
  a17=(a17-a26);
  a17=(a57*a17);
  a40=(a50*a40);
  a17=(a17+a40);
  a37=(a37+a17);
  a37=(a68*a37);
  a34=(a65*a34);
  a32=(a01*a32);
  a34=(a34+a32);
  a32=(a13*a20);
  a34=(a34-a32);
  a29=(a29*a34);
  a65=(a65*a36);
  a01=(a01*a20);
  a65=(a65+a01);
  a13=(a13*a16);
  a65=(a65+a13);
  a51=(a51*a65);
  a29=(a29-a51);
  a29=(a46*a29);
  a38=(a38*a65);
  a42=(a42*a34);
  a38=(a38+a42);
  a38=(a57*a38);
  a50=(a50*a65);
  a38=(a38+a50);
  a29=(a29-a38);
  a29=(a60*a29);
  a37=(a37-a29);
  if (res[0]!=0) res[0][23]=a37;
  if (res[0]!=0) res[0][24]=a10;
  if (res[0]!=0) res[0][25]=a10;
  if (res[0]!=0) res[0][26]=a10;
  a37=NNOSC_M(sin)(a28);
  a29=(a11*a37);
  a38=(a35*a29);
  a50=(a00*a37);
  a38=(a38-a50);
  a28=NNOSC_M(cos)(a28);
  a50=(a18*a28);
  a50=(a28+a50);
  a65=(a39*a50);
  a38=(a38-a65);
  a47=(a47*a38);
  a00=(a00*a28);
  a65=(a11*a28);
  a35=(a35*a65);
  a00=(a00-a35);
  a39=(a39*a37);
  a00=(a00-a39);
  a52=(a52*a00);
  a47=(a47-a52);
  a52=(a54*a47);
  a53=(a53*a38);
  a52=(a52-a53);
  if (res[0]!=0) res[0][27]=a52;
  a47=(a48*a47);
  a44=(a44*a38);
  a47=(a47+a44);
  a47=(a47/a56);
  a47=(a14*a47);
  a00=(a46*a00);
  a38=(a57*a38);
  a00=(a00+a38);
  a00=(a59*a00);
  a47=(a47-a00);
  if (res[0]!=0) res[0][28]=a47;
  a47=(a58*a65);
  a00=(a61*a28);
  a47=(a47+a00);
  a00=(a21*a37);
  a47=(a47-a00);
  a47=(a46*a47);
  a58=(a58*a29);
  a61=(a61*a37);
  a58=(a58+a61);
  a21=(a21*a50);
  a58=(a58+a21);
  a58=(a57*a58);
  a47=(a47-a58);
  a47=(a68*a47);
  a65=(a67*a65);
  a28=(a69*a28);
  a65=(a65+a28);
  a28=(a19*a37);
  a65=(a65-a28);
  a46=(a46*a65);
  a67=(a67*a29);
  a69=(a69*a37);
  a67=(a67+a69);
  a19=(a19*a50);
  a67=(a67+a19);
  a57=(a57*a67);
  a46=(a46-a57);
  a46=(a60*a46);
  a47=(a47-a46);
  if (res[0]!=0) res[0][29]=a47;
  if (res[0]!=0) res[0][30]=a10;
  if (res[0]!=0) res[0][31]=a10;
  if (res[0]!=0) res[0][32]=a10;
  a10=NNOSC_M(sin)(a45);
  a47=(a43*a10);
  a46=(a11*a10);
  a46=(a30*a46);
  a47=(a47-a46);
  a45=NNOSC_M(cos)(a45);
  a18=(a18*a45);
  a18=(a45+a18);
  a18=(a49*a18);
  a47=(a47-a18);
  a54=(a54*a47);
  if (res[0]!=0) res[0][33]=a54;
  a48=(a48*a47);
  a48=(a48/a56);
  a14=(a14*a48);
  a11=(a11*a45);
  a30=(a30*a11);
  a43=(a43*a45);
  a30=(a30-a43);
  a49=(a49*a10);
  a30=(a30-a49);
  a59=(a59*a30);
  a14=(a14-a59);
  if (res[0]!=0) res[0][34]=a14;
  a62=(a62*a11);
  a64=(a64*a45);
  a62=(a62-a64);
  a02=(a02*a10);
  a62=(a62-a02);
  a68=(a68*a62);
  a70=(a70*a11);
  a72=(a72*a45);
  a70=(a70-a72);
  a66=(a66*a10);
  a70=(a70-a66);
  a60=(a60*a70);
  a68=(a68-a60);
  if (res[0]!=0) res[0][35]=a68;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_J(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_J_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_J_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_J_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_J_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_J_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_J_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_J_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_J_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_J_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "J";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_J_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_J_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_J_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_J_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



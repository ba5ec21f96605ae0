/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_M_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_M_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_M_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_M_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_M:(q[6])->(M[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56;
  a00=3.4999999999999998e-01;
  a01=arg[0]? arg[0][1] : 0;
  a02=NNOSC_M(sin)(a01);
  a03=1.3000000000000000e-01;
  a04=6.6000000000000003e-02;
  a05=1.8000000000000000e-03;
  a06=2.9999999999999997e-04;
  a07=2.1999999999999998e-04;
  a08=2.4424906541753442e-20;
  a09=arg[0]? arg[0][5] : 0;
  a10=NNOSC_M(sin)(a09);
  a11=(a08*a10);
  a12=2.2204460492503131e-16;
  a13=(a12*a10);
  a14=(a11*a13);
  a09=NNOSC_M(cos)(a09);
  a08=(a08*a09);
  a15=(a12*a09);
  a16=(a08*a15);
  a14=(a14+a16);
  a07=(a07-a14);
  a16=1.0999999999999999e-04;
  a17=(a16*a10);
  a18=(a17*a10);
  a16=(a16*a09);
  a19=(a16*a09);
  a18=(a18+a19);
  a07=(a07-a18);
  a19=4.0000000000000003e-05;
  a07=(a07+a19);
  a07=(a06+a07);
  a20=7.2870697674418466e-05;
  a07=(a07+a20);
  a21=4.0000000000000002e-04;
  a18=(a18+a19);
  a21=(a21+a18);
  a21=(a21+a20);
  a07=(a07-a21);
  a14=(a14+a19);
  a06=(a06+a14);
  a14=3.5928027832205270e-36;
  a06=(a06+a14);
  a06=(a06-a21);
  a14=(a07+a06);
  a20=arg[0]? arg[0][4] : 0;
  a18=NNOSC_M(sin)(a20);
  a22=(a12*a18);
  a23=(a22*a07);
  a20=NNOSC_M(cos)(a20);
  a24=(a12*a20);
  a11=(a11*a09);
  a25=4.9303806576313238e-32;
  a26=(a25*a10);
  a10=(a10+a26);
  a08=(a08*a10);
  a11=(a11-a08);
  a08=(a24*a11);
  a10=(a16*a10);
  a09=(a17*a09);
  a10=(a10-a09);
  a09=(((casadi_real)2.)*a10);
  a08=(a08-a09);
  a23=(a23+a08);
  a08=(a23*a22);
  a09=(a22*a11);
  a26=(a24*a06);
  a27=-2.2204460492503141e-20;
  a17=(a17*a13);
  a16=(a16*a15);
  a17=(a17+a16);
  a27=(a27-a17);
  a17=1.6180545275727646e-20;
  a27=(a27-a17);
  a17=(((casadi_real)2.)*a27);
  a26=(a26-a17);
  a09=(a09+a26);
  a26=(a09*a24);
  a08=(a08+a26);
  a14=(a14-a08);
  a07=(a18*a07);
  a26=(a20*a11);
  a17=4.4408920985006262e-16;
  a16=(a17*a10);
  a26=(a26+a16);
  a07=(a07+a26);
  a26=(a07*a18);
  a11=(a18*a11);
  a06=(a20*a06);
  a16=(a17*a27);
  a06=(a06+a16);
  a11=(a11+a06);
  a06=(a11*a20);
  a26=(a26+a06);
  a14=(a14-a26);
  a14=(a14+a21);
  a14=(a05+a14);
  a06=2.8208000000000005e-01;
  a16=1.1634144591899851e-18;
  a15=1.4871824701955569e-18;
  a15=(a15*a20);
  a13=-1.4871824701955569e-18;
  a15=(a15+a13);
  a16=(a16-a15);
  a13=casadi_sq(a16);
  a28=4.5079999999999992e-01;
  a29=4.3180000000000002e-01;
  a30=6.6976744186046438e-03;
  a31=(a30*a20);
  a32=3.3022084404600458e-34;
  a31=(a31+a32);
  a31=(a29+a31);
  a28=(a28-a31);
  a32=casadi_sq(a28);
  a13=(a13+a32);
  a13=(a06*a13);
  a14=(a14+a13);
  a13=1.2999999999999999e-03;
  a26=(a26+a21);
  a13=(a13+a26);
  a26=(a25*a18);
  a26=(a18+a26);
  a30=(a30*a26);
  a32=casadi_sq(a30);
  a33=casadi_sq(a16);
  a32=(a32+a33);
  a32=(a06*a32);
  a13=(a13+a32);
  a14=(a14-a13);
  a08=(a08+a21);
  a05=(a05+a08);
  a30=casadi_sq(a30);
  a08=casadi_sq(a28);
  a30=(a30+a08);
  a30=(a06*a30);
  a05=(a05+a30);
  a05=(a05-a13);
  a30=(a14+a05);
  a08=arg[0]? arg[0][3] : 0;
  a32=NNOSC_M(sin)(a08);
  a33=(a12*a32);
  a34=(a33*a14);
  a08=NNOSC_M(cos)(a08);
  a35=(a12*a08);
  a23=(a23*a20);
  a09=(a09*a26);
  a23=(a23-a09);
  a09=(a20*a10);
  a36=(a18*a27);
  a09=(a09-a36);
  a23=(a23+a09);
  a09=1.8892799999999984e-03;
  a36=(a09*a26);
  a36=(a36*a16);
  a23=(a23-a36);
  a36=(a35*a23);
  a37=(a07*a20);
  a38=(a11*a26);
  a37=(a37-a38);
  a38=(a24*a10);
  a39=(a22*a27);
  a38=(a38-a39);
  a37=(a37-a38);
  a09=(a09*a26);
  a09=(a09*a28);
  a37=(a37-a09);
  a09=(((casadi_real)2.)*a37);
  a36=(a36+a09);
  a34=(a34+a36);
  a36=(a34*a33);
  a09=(a33*a23);
  a38=(a35*a05);
  a39=-1.1102230246251566e-19;
  a07=(a07*a22);
  a11=(a11*a24);
  a07=(a07+a11);
  a11=(a20*a27);
  a40=(a26*a10);
  a11=(a11+a40);
  a07=(a07-a11);
  a39=(a39+a07);
  a06=(a06*a16);
  a06=(a06*a28);
  a39=(a39-a06);
  a06=(((casadi_real)2.)*a39);
  a38=(a38+a06);
  a09=(a09+a38);
  a38=(a09*a35);
  a36=(a36+a38);
  a30=(a30-a36);
  a38=(a17*a37);
  a06=(a08*a23);
  a38=(a38-a06);
  a14=(a32*a14);
  a38=(a38-a14);
  a14=(a38*a32);
  a06=(a17*a39);
  a05=(a08*a05);
  a06=(a06-a05);
  a23=(a32*a23);
  a06=(a06-a23);
  a23=(a06*a08);
  a14=(a14+a23);
  a30=(a30+a14);
  a30=(a30+a13);
  a04=(a04+a30);
  a30=9.9173553719008267e-01;
  a23=7.0000000000000007e-02;
  a05=7.6319988522863028e-19;
  a28=3.4400000000000008e-01;
  a15=(a28*a15);
  a05=(a05+a15);
  a15=(a35*a05);
  a16=2.9572479999999995e-01;
  a28=(a28*a31);
  a16=(a16+a28);
  a15=(a15+a16);
  a28=2.3039999999999979e-03;
  a28=(a28*a26);
  a31=(a33*a28);
  a15=(a15-a31);
  a23=(a23-a15);
  a31=casadi_sq(a23);
  a07=1.6414999999999999e-01;
  a11=1.5004999999999999e-01;
  a40=(a32*a28);
  a41=(a12*a16);
  a42=(a08*a05);
  a41=(a41-a42);
  a40=(a40+a41);
  a40=(a11+a40);
  a07=(a07-a40);
  a41=casadi_sq(a07);
  a31=(a31+a41);
  a31=(a30*a31);
  a04=(a04+a31);
  a31=8.5999999999999993e-02;
  a14=(a13-a14);
  a31=(a31+a14);
  a14=2.0299999999999999e-02;
  a41=(a08*a28);
  a42=(a25*a32);
  a42=(a32+a42);
  a43=(a42*a05);
  a41=(a41+a43);
  a41=(a14-a41);
  a43=casadi_sq(a41);
  a44=casadi_sq(a23);
  a43=(a43+a44);
  a43=(a30*a43);
  a31=(a31+a43);
  a04=(a04-a31);
  a43=1.2499999999999997e-02;
  a36=(a36+a13);
  a43=(a43+a36);
  a36=casadi_sq(a41);
  a44=casadi_sq(a07);
  a36=(a36+a44);
  a36=(a30*a36);
  a43=(a43+a36);
  a43=(a43-a31);
  a36=(a04+a43);
  a44=arg[0]? arg[0][2] : 0;
  a45=NNOSC_M(sin)(a44);
  a04=(a45*a04);
  a44=NNOSC_M(cos)(a44);
  a34=(a34*a08);
  a09=(a09*a42);
  a34=(a34-a09);
  a09=(a32*a39);
  a46=(a08*a37);
  a09=(a09-a46);
  a34=(a34+a09);
  a09=(a30*a41);
  a09=(a09*a23);
  a34=(a34+a09);
  a09=(a44*a34);
  a04=(a04+a09);
  a09=(a04*a45);
  a34=(a45*a34);
  a43=(a44*a43);
  a34=(a34+a43);
  a43=(a34*a44);
  a09=(a09+a43);
  a36=(a36-a09);
  a36=(a36+a31);
  a03=(a03+a36);
  a36=4.4891257995735598e+00;
  a43=6.0000000000000001e-03;
  a46=2.0661157024793389e-01;
  a47=(a46*a41);
  a48=(a45*a47);
  a49=5.5537190082644634e-02;
  a15=(a46*a15);
  a49=(a49+a15);
  a15=(a44*a49);
  a48=(a48+a15);
  a43=(a43-a48);
  a15=casadi_sq(a43);
  a50=2.2750000000000001e-01;
  a51=1.3023471074380166e-01;
  a46=(a46*a40);
  a51=(a51+a46);
  a50=(a50-a51);
  a46=casadi_sq(a50);
  a15=(a15+a46);
  a15=(a36*a15);
  a03=(a03+a15);
  a15=5.3900000000000003e-01;
  a15=(a15+a31);
  a46=6.8000000000000005e-02;
  a40=(a44*a47);
  a52=(a45*a49);
  a40=(a40-a52);
  a40=(a29+a40);
  a46=(a46-a40);
  a52=casadi_sq(a46);
  a53=casadi_sq(a43);
  a52=(a52+a53);
  a52=(a36*a52);
  a15=(a15+a52);
  a03=(a03-a15);
  a03=(a02*a03);
  a01=NNOSC_M(cos)(a01);
  a04=(a04*a44);
  a34=(a34*a45);
  a04=(a04-a34);
  a34=(a36*a46);
  a34=(a34*a43);
  a04=(a04-a34);
  a34=(a01*a04);
  a52=(a38*a08);
  a53=(a06*a42);
  a52=(a52-a53);
  a53=(a35*a37);
  a54=(a33*a39);
  a53=(a53-a54);
  a52=(a52-a53);
  a53=(a30*a41);
  a53=(a53*a07);
  a52=(a52+a53);
  a53=(((casadi_real)2.)*a52);
  a54=(a53*a44);
  a55=-1.6320278461989800e-17;
  a38=(a38*a33);
  a06=(a06*a35);
  a38=(a38+a06);
  a06=(a08*a39);
  a56=(a42*a37);
  a06=(a06+a56);
  a38=(a38-a06);
  a55=(a55+a38);
  a30=(a30*a23);
  a30=(a30*a07);
  a55=(a55-a30);
  a30=(((casadi_real)2.)*a55);
  a07=(a30*a45);
  a54=(a54-a07);
  a07=(a44*a52);
  a23=(a45*a55);
  a07=(a07-a23);
  a54=(a54-a07);
  a07=(a36*a46);
  a07=(a07*a50);
  a54=(a54-a07);
  a07=(a17*a54);
  a34=(a34+a07);
  a03=(a03+a34);
  a03=(a03*a02);
  a04=(a02*a04);
  a34=5.2400000000000002e-01;
  a09=(a09+a31);
  a34=(a34+a09);
  a46=casadi_sq(a46);
  a09=casadi_sq(a50);
  a46=(a46+a09);
  a46=(a36*a46);
  a34=(a34+a46);
  a34=(a34-a15);
  a34=(a01*a34);
  a53=(a53*a45);
  a30=(a30*a44);
  a53=(a53+a30);
  a30=(a44*a55);
  a46=(a45*a52);
  a30=(a30+a46);
  a53=(a53-a30);
  a36=(a36*a43);
  a36=(a36*a50);
  a53=(a53-a36);
  a17=(a17*a53);
  a34=(a34+a17);
  a04=(a04+a34);
  a04=(a04*a01);
  a03=(a03+a04);
  a03=(a03+a15);
  a00=(a00+a03);
  a03=2.3449999999999999e+01;
  a04=5.0456289978678036e-02;
  a34=2.5799573560767591e-01;
  a40=(a34*a40);
  a04=(a04+a40);
  a40=(a01*a04);
  a25=(a25*a02);
  a25=(a02+a25);
  a17=4.4520255863539446e-03;
  a48=(a34*a48);
  a17=(a17+a48);
  a25=(a25*a17);
  a40=(a40-a25);
  a40=casadi_sq(a40);
  a25=(a12*a02);
  a25=(a25*a04);
  a48=(a12*a01);
  a48=(a48*a17);
  a36=1.6880597014925372e-01;
  a34=(a34*a51);
  a36=(a36+a34);
  a48=(a48-a36);
  a25=(a25+a48);
  a25=casadi_sq(a25);
  a40=(a40+a25);
  a40=(a03*a40);
  a00=(a00+a40);
  a40=7.8402996864200003e-01;
  a00=(a00+a40);
  if (res[0]!=0) res[0][0]=a00;
  a00=(a03*a04);
  a00=(a00*a36);
  a54=(a54-a00);
  a54=(a02*a54);
  a00=(a03*a17);
  a00=(a00*a36);
  a53=(a53-a00);
  a53=(a01*a53);
  a04=casadi_sq(a04);
  a17=casadi_sq(a17);
  a04=(a04+a17);
  a03=(a03*a04);
  a15=(a15+a03);
  a03=(a12*a15);
  a53=(a53+a03);
  a54=(a54+a53);
  if (res[0]!=0) res[0][1]=a54;
  a53=1.2500000000000000e+00;
  a03=(a53*a41);
  a03=(a03*a51);
  a52=(a52-a03);
  a03=(a44*a52);
  a04=6.0499999999999998e+00;
  a17=(a04*a49);
  a17=(a17*a51);
  a55=(a55-a17);
  a17=(a45*a55);
  a03=(a03-a17);
  a03=(a02*a03);
  a52=(a45*a52);
  a55=(a44*a55);
  a52=(a52+a55);
  a52=(a01*a52);
  a47=casadi_sq(a47);
  a55=casadi_sq(a49);
  a47=(a47+a55);
  a04=(a04*a47);
  a31=(a31+a04);
  a04=-6.0499999999999998e+00;
  a04=(a04*a49);
  a04=(a45*a04);
  a41=(a53*a41);
  a41=(a44*a41);
  a04=(a04+a41);
  a04=(a29*a04);
  a04=(a31+a04);
  a41=(a12*a04);
  a52=(a52+a41);
  a03=(a03+a52);
  if (res[0]!=0) res[0][2]=a03;
  a52=2.8799999999999971e-03;
  a41=(a52*a26);
  a41=(a41*a16);
  a37=(a37+a41);
  a41=(a08*a37);
  a49=(a53*a05);
  a49=(a49*a16);
  a39=(a39-a49);
  a49=(a42*a39);
  a41=(a41-a49);
  a49=-1.2500000000000000e+00;
  a49=(a49*a05);
  a16=(a33*a49);
  a52=(a52*a26);
  a47=(a35*a52);
  a16=(a16-a47);
  a47=(a11*a16);
  a41=(a41-a47);
  a47=(a44*a41);
  a55=(a33*a37);
  a17=(a35*a39);
  a28=casadi_sq(a28);
  a05=casadi_sq(a05);
  a28=(a28+a05);
  a53=(a53*a28);
  a13=(a13+a53);
  a17=(a17+a13);
  a55=(a55+a17);
  a17=(a08*a49);
  a53=(a42*a52);
  a17=(a17+a53);
  a53=(a11*a17);
  a52=(a08*a52);
  a49=(a32*a49);
  a52=(a52-a49);
  a49=(a14*a52);
  a53=(a53-a49);
  a55=(a55+a53);
  a53=(a45*a55);
  a47=(a47-a53);
  a47=(a02*a47);
  a41=(a45*a41);
  a55=(a44*a55);
  a41=(a41+a55);
  a52=(a29*a52);
  a41=(a41-a52);
  a41=(a01*a41);
  a52=(a12*a13);
  a39=(a08*a39);
  a52=(a52-a39);
  a37=(a32*a37);
  a52=(a52-a37);
  a37=(a14*a16);
  a52=(a52+a37);
  a17=(a45*a17);
  a16=(a44*a16);
  a17=(a17+a16);
  a17=(a29*a17);
  a17=(a52+a17);
  a16=(a12*a17);
  a41=(a41+a16);
  a47=(a47+a41);
  if (res[0]!=0) res[0][3]=a47;
  a41=(a20*a10);
  a16=4.2830855141631998e-21;
  a27=(a27-a16);
  a16=(a26*a27);
  a41=(a41-a16);
  a16=-2.7613111797108986e-19;
  a16=(a16*a18);
  a41=(a41-a16);
  a16=(a08*a41);
  a22=(a22*a10);
  a24=(a24*a27);
  a37=1.9289302325581356e-05;
  a21=(a21+a37);
  a24=(a24-a21);
  a22=(a22+a24);
  a24=-1.2435839999999988e-03;
  a24=(a24*a20);
  a22=(a22+a24);
  a24=(a42*a22);
  a16=(a16-a24);
  a24=-2.8799999999999971e-03;
  a37=(a24*a20);
  a39=(a33*a37);
  a55=-6.3948846218408953e-19;
  a53=(a55*a18);
  a49=(a35*a53);
  a24=(a24*a18);
  a49=(a49+a24);
  a39=(a39+a49);
  a49=(a11*a39);
  a16=(a16-a49);
  a49=(a44*a16);
  a24=(a33*a41);
  a28=(a35*a22);
  a10=(a18*a10);
  a27=(a20*a27);
  a05=(a12*a21);
  a27=(a27+a05);
  a10=(a10+a27);
  a28=(a28+a10);
  a24=(a24+a28);
  a28=(a08*a37);
  a27=(a42*a53);
  a28=(a28-a27);
  a11=(a11*a28);
  a55=(a55*a18);
  a53=(a08*a53);
  a55=(a55-a53);
  a37=(a32*a37);
  a55=(a55-a37);
  a37=(a14*a55);
  a11=(a11-a37);
  a24=(a24+a11);
  a11=(a45*a24);
  a49=(a49-a11);
  a49=(a02*a49);
  a16=(a45*a16);
  a24=(a44*a24);
  a16=(a16+a24);
  a55=(a29*a55);
  a16=(a16-a55);
  a16=(a01*a16);
  a55=(a12*a10);
  a22=(a08*a22);
  a55=(a55-a22);
  a41=(a32*a41);
  a55=(a55-a41);
  a14=(a14*a39);
  a55=(a55+a14);
  a28=(a45*a28);
  a39=(a44*a39);
  a28=(a28+a39);
  a29=(a29*a28);
  a29=(a55+a29);
  a28=(a12*a29);
  a16=(a16+a28);
  a49=(a49+a16);
  if (res[0]!=0) res[0][4]=a49;
  a16=8.8817841970012530e-21;
  a28=(a16*a20);
  a39=-8.8817841970012530e-21;
  a28=(a28+a39);
  a35=(a35*a28);
  a20=(a19*a20);
  a39=1.9721522630525297e-36;
  a20=(a20+a39);
  a35=(a35+a20);
  a19=(a19*a26);
  a33=(a33*a19);
  a35=(a35-a33);
  a33=(a44*a35);
  a26=(a08*a19);
  a42=(a42*a28);
  a26=(a26+a42);
  a42=(a45*a26);
  a33=(a33-a42);
  a01=(a01*a33);
  a32=(a32*a19);
  a19=(a12*a20);
  a08=(a08*a28);
  a19=(a19-a08);
  a32=(a32+a19);
  a12=(a12*a32);
  a01=(a01+a12);
  a44=(a44*a26);
  a45=(a45*a35);
  a44=(a44+a45);
  a02=(a02*a44);
  a01=(a01-a02);
  if (res[0]!=0) res[0][5]=a01;
  if (res[0]!=0) res[0][6]=a54;
  a54=2.3248148450000001e+00;
  a15=(a15+a54);
  if (res[0]!=0) res[0][7]=a15;
  if (res[0]!=0) res[0][8]=a04;
  if (res[0]!=0) res[0][9]=a17;
  if (res[0]!=0) res[0][10]=a29;
  if (res[0]!=0) res[0][11]=a32;
  if (res[0]!=0) res[0][12]=a03;
  if (res[0]!=0) res[0][13]=a04;
  a04=5.7687333193800006e-01;
  a31=(a31+a04);
  if (res[0]!=0) res[0][14]=a31;
  if (res[0]!=0) res[0][15]=a52;
  if (res[0]!=0) res[0][16]=a55;
  if (res[0]!=0) res[0][17]=a32;
  if (res[0]!=0) res[0][18]=a47;
  if (res[0]!=0) res[0][19]=a17;
  if (res[0]!=0) res[0][20]=a52;
  a52=1.9079062612368000e-01;
  a13=(a13+a52);
  if (res[0]!=0) res[0][21]=a13;
  if (res[0]!=0) res[0][22]=a10;
  if (res[0]!=0) res[0][23]=a20;
  if (res[0]!=0) res[0][24]=a49;
  if (res[0]!=0) res[0][25]=a29;
  if (res[0]!=0) res[0][26]=a55;
  if (res[0]!=0) res[0][27]=a10;
  a10=1.7070629165700002e-01;
  a21=(a21+a10);
  if (res[0]!=0) res[0][28]=a21;
  if (res[0]!=0) res[0][29]=a16;
  if (res[0]!=0) res[0][30]=a01;
  if (res[0]!=0) res[0][31]=a32;
  if (res[0]!=0) res[0][32]=a32;
  if (res[0]!=0) res[0][33]=a20;
  if (res[0]!=0) res[0][34]=a16;
  a16=1.9410450566800005e-01;
  if (res[0]!=0) res[0][35]=a16;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_M(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_M_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_M_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_M_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_M_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_M_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_M_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_M_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_M_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_M_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "M";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_M_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_M_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_M_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_M_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_Jdot_basic_ ## ID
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

/* Configuration this file was compiled with */
CASADI_SYMBOL_EXPORT void puma560_Jdot_basic_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_Jdot_basic_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_Jdot_basic_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_Jdot_basic:(q[6],qd[6])->(Jdot[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89;
  a00=arg[0]? arg[0][0] : 0;
  a01=NNOSC_M(sin)(a00);
  a02=arg[0]? arg[0][1] : 0;
  a03=NNOSC_M(cos)(a02);
  a04=(a01*a03);
  a00=NNOSC_M(cos)(a00);
  a05=2.2204460492503131e-16;
  a02=NNOSC_M(sin)(a02);
  a06=(a05*a02);
  a07=(a00*a06);
  a04=(a04+a07);
  a07=arg[0]? arg[0][2] : 0;
  a08=NNOSC_M(cos)(a07);
  a09=(a04*a08);
  a10=(a05*a03);
  a11=(a00*a10);
  a12=4.9303806576313238e-32;
  a13=(a12*a02);
  a13=(a02+a13);
  a14=(a01*a13);
  a11=(a11-a14);
  a07=NNOSC_M(sin)(a07);
  a14=(a11*a07);
  a09=(a09+a14);
  a14=arg[0]? arg[0][3] : 0;
  a15=NNOSC_M(cos)(a14);
  a16=(a09*a15);
  a17=(a11*a08);
  a18=(a04*a07);
  a17=(a17-a18);
  a14=NNOSC_M(sin)(a14);
  a18=(a05*a14);
  a19=(a17*a18);
  a20=(a00*a14);
  a19=(a19+a20);
  a16=(a16+a19);
  a19=arg[0]? arg[0][4] : 0;
  a20=NNOSC_M(cos)(a19);
  a21=(a16*a20);
  a22=(a05*a15);
  a23=(a17*a22);
  a24=(a00*a15);
  a23=(a23+a24);
  a24=(a12*a14);
  a24=(a14+a24);
  a25=(a09*a24);
  a23=(a23-a25);
  a19=NNOSC_M(sin)(a19);
  a25=(a05*a19);
  a26=(a23*a25);
  a27=(a05*a00);
  a27=(a17-a27);
  a28=(a27*a19);
  a26=(a26+a28);
  a21=(a21+a26);
  a26=arg[0]? arg[0][5] : 0;
  a28=NNOSC_M(cos)(a26);
  a29=(a21*a28);
  a30=(a05*a20);
  a31=(a23*a30);
  a32=(a27*a20);
  a31=(a31+a32);
  a32=(a12*a19);
  a32=(a19+a32);
  a33=(a16*a32);
  a31=(a31-a33);
  a26=NNOSC_M(sin)(a26);
  a33=(a05*a26);
  a34=(a31*a33);
  a35=(a05*a27);
  a35=(a35-a23);
  a36=(a35*a26);
  a34=(a34-a36);
  a29=(a29+a34);
  a34=4.3180000000000002e-01;
  a36=arg[1]? arg[1][1] : 0;
  a37=arg[1]? arg[1][0] : 0;
  a38=(a05*a37);
  a36=(a36+a38);
  a38=(a34*a36);
  a39=(a07*a38);
  a40=1.5004999999999999e-01;
  a41=(a03*a37);
  a42=(a08*a41);
  a37=(a02*a37);
  a43=(a07*a37);
  a42=(a42-a43);
  a43=(a40*a42);
  a43=(a39+a43);
  a44=(a15*a43);
  a38=(a08*a38);
  a45=(a08*a37);
  a46=(a07*a41);
  a45=(a45+a46);
  a46=(a40*a45);
  a47=2.0299999999999999e-02;
  a48=arg[1]? arg[1][2] : 0;
  a48=(a48+a36);
  a49=(a47*a48);
  a46=(a46-a49);
  a46=(a38-a46);
  a49=(a18*a46);
  a50=(a34*a41);
  a51=(a47*a42);
  a51=(a50+a51);
  a52=(a14*a51);
  a49=(a49+a52);
  a44=(a44+a49);
  a49=(a22*a42);
  a52=(a15*a48);
  a49=(a49-a52);
  a52=(a24*a45);
  a49=(a49-a52);
  a52=(a34*a49);
  a52=(a44+a52);
  a53=(a20*a52);
  a54=(a22*a46);
  a55=(a15*a51);
  a54=(a54+a55);
  a43=(a24*a43);
  a54=(a54-a43);
  a43=(a15*a45);
  a55=(a18*a42);
  a56=(a14*a48);
  a55=(a55-a56);
  a43=(a43+a55);
  a55=(a34*a43);
  a55=(a54-a55);
  a56=(a25*a55);
  a51=(a05*a51);
  a46=(a46-a51);
  a51=(a19*a46);
  a56=(a56+a51);
  a53=(a53+a56);
  a56=(a28*a53);
  a51=(a30*a55);
  a57=(a20*a46);
  a51=(a51+a57);
  a52=(a32*a52);
  a51=(a51-a52);
  a52=(a33*a51);
  a57=(a05*a46);
  a57=(a57-a55);
  a55=(a26*a57);
  a52=(a52-a55);
  a56=(a56+a52);
  a52=(a29*a56);
  a55=(a05*a28);
  a58=(a31*a55);
  a59=(a35*a28);
  a58=(a58-a59);
  a59=(a12*a26);
  a59=(a26+a59);
  a60=(a21*a59);
  a58=(a58-a60);
  a60=(a55*a51);
  a61=(a28*a57);
  a60=(a60-a61);
  a61=(a59*a53);
  a60=(a60-a61);
  a61=(a58*a60);
  a62=(a05*a35);
  a62=(a31+a62);
  a63=(a05*a57);
  a63=(a51+a63);
  a64=(a62*a63);
  a61=(a61+a64);
  a52=(a52+a61);
  a61=6.7183000000000004e-01;
  a64=(a34*a02);
  a64=(a61+a64);
  a65=(a02*a08);
  a66=(a03*a07);
  a65=(a65+a66);
  a66=(a47*a65);
  a67=3.3317792969000945e-17;
  a66=(a66+a67);
  a66=(a64+a66);
  a67=(a03*a08);
  a68=(a02*a07);
  a67=(a67-a68);
  a12=(a67+a12);
  a68=(a34*a12);
  a68=(a66+a68);
  a69=(a00*a03);
  a06=(a01*a06);
  a69=(a69-a06);
  a06=(a69*a08);
  a13=(a00*a13);
  a10=(a01*a10);
  a13=(a13+a10);
  a10=(a13*a07);
  a06=(a06-a10);
  a10=(a06*a15);
  a07=(a69*a07);
  a08=(a13*a08);
  a07=(a07+a08);
  a08=(a07*a18);
  a70=(a01*a14);
  a08=(a08+a70);
  a10=(a10-a08);
  a08=(a10*a20);
  a70=(a05*a01);
  a70=(a70-a07);
  a71=(a70*a19);
  a72=(a06*a24);
  a73=(a07*a22);
  a74=(a01*a15);
  a73=(a73+a74);
  a72=(a72+a73);
  a73=(a72*a25);
  a71=(a71-a73);
  a08=(a08+a71);
  a71=(a08*a28);
  a73=(a70*a20);
  a74=(a72*a30);
  a73=(a73-a74);
  a74=(a10*a32);
  a73=(a73-a74);
  a74=(a73*a33);
  a75=(a05*a70);
  a75=(a72+a75);
  a76=(a75*a26);
  a74=(a74-a76);
  a71=(a71+a74);
  a74=(a20*a43);
  a76=(a25*a49);
  a77=arg[1]? arg[1][3] : 0;
  a78=(a05*a48);
  a78=(a42+a78);
  a77=(a77+a78);
  a78=(a19*a77);
  a76=(a76+a78);
  a74=(a74+a76);
  a76=(a28*a74);
  a78=(a30*a49);
  a79=(a20*a77);
  a78=(a78+a79);
  a79=(a32*a43);
  a78=(a78-a79);
  a79=(a33*a78);
  a80=arg[1]? arg[1][4] : 0;
  a81=(a05*a77);
  a81=(a81-a49);
  a80=(a80+a81);
  a81=(a26*a80);
  a79=(a79-a81);
  a76=(a76+a79);
  a79=(a71*a76);
  a81=(a73*a55);
  a82=(a75*a28);
  a81=(a81-a82);
  a82=(a08*a59);
  a81=(a81-a82);
  a82=(a55*a78);
  a83=(a28*a80);
  a82=(a82-a83);
  a83=(a59*a74);
  a82=(a82-a83);
  a83=(a81*a82);
  a84=(a05*a75);
  a84=(a73+a84);
  a85=arg[1]? arg[1][5] : 0;
  a86=(a05*a80);
  a86=(a78+a86);
  a85=(a85+a86);
  a86=(a84*a85);
  a83=(a83+a86);
  a79=(a79+a83);
  a83=(a68*a79);
  a86=(a34*a69);
  a87=(a47*a06);
  a88=(a40*a01);
  a87=(a87+a88);
  a87=(a86+a87);
  a88=(a34*a70);
  a88=(a87+a88);
  a89=(a65*a15);
  a18=(a67*a18);
  a14=(a05*a14);
  a18=(a18-a14);
  a89=(a89+a18);
  a18=(a89*a20);
  a22=(a67*a22);
  a15=(a05*a15);
  a22=(a22-a15);
  a24=(a65*a24);
  a22=(a22-a24);
  a25=(a22*a25);
  a19=(a12*a19);
  a25=(a25+a19);
  a18=(a18+a25);
  a25=(a18*a28);
  a30=(a22*a30);
  a20=(a12*a20);
  a30=(a30+a20);
  a32=(a89*a32);
  a30=(a30-a32);
  a33=(a30*a33);
  a32=(a05*a12);
  a32=(a32-a22);
  a26=(a32*a26);
  a33=(a33-a26);
  a25=(a25+a33);
  a33=(a25*a76);
  a55=(a30*a55);
  a28=(a32*a28);
  a55=(a55-a28);
  a59=(a18*a59);
  a55=(a55-a59);
  a59=(a55*a82);
  a28=(a05*a32);
  a28=(a30+a28);
  a26=(a28*a85);
  a59=(a59+a26);
  a33=(a33+a59);
  a59=(a88*a33);
  a83=(a83-a59);
  a52=(a52+a83);
  a83=(a33*a88);
  a59=(a79*a68);
  a83=(a83-a59);
  a83=(a52+a83);
  a83=(-a83);
  if (res[0]!=0) res[0][0]=a83;
  a71=(a71*a56);
  a81=(a81*a60);
  a83=(a84*a63);
  a81=(a81+a83);
  a71=(a71+a81);
  a81=(a34*a04);
  a47=(a47*a09);
  a40=(a40*a00);
  a47=(a47-a40);
  a47=(a81+a47);
  a34=(a34*a27);
  a34=(a47+a34);
  a40=(a34*a33);
  a29=(a29*a76);
  a58=(a58*a82);
  a85=(a62*a85);
  a58=(a58+a85);
  a29=(a29+a58);
  a58=(a68*a29);
  a40=(a40-a58);
  a71=(a71+a40);
  a40=(a29*a68);
  a58=(a33*a34);
  a40=(a40-a58);
  a40=(a71+a40);
  if (res[0]!=0) res[0][1]=a40;
  a40=0.;
  if (res[0]!=0) res[0][2]=a40;
  if (res[0]!=0) res[0][3]=a40;
  if (res[0]!=0) res[0][4]=a40;
  if (res[0]!=0) res[0][5]=a40;
  a40=1.4917622692678379e-16;
  a58=(a69*a37);
  a85=(a01*a36);
  a13=(a13*a41);
  a85=(a85-a13);
  a58=(a58+a85);
  a85=(a40*a58);
  a02=(a02*a37);
  a03=(a03*a41);
  a13=(a05*a36);
  a03=(a03+a13);
  a02=(a02+a03);
  a03=(a61*a01);
  a13=(a02*a03);
  a85=(a85-a13);
  a13=(a58*a00);
  a37=(a04*a37);
  a11=(a11*a41);
  a36=(a00*a36);
  a11=(a11-a36);
  a37=(a37+a11);
  a11=(a37*a01);
  a13=(a13+a11);
  a11=(a34*a13);
  a36=(a02*a01);
  a82=(a05*a58);
  a36=(a36-a82);
  a82=(a68*a36);
  a11=(a11+a82);
  a85=(a85+a11);
  a11=(a33*a88);
  a82=(a79*a68);
  a11=(a11-a82);
  a11=(a52+a11);
  a82=(a05*a11);
  a25=(a25*a56);
  a55=(a55*a60);
  a63=(a28*a63);
  a55=(a55+a63);
  a25=(a25+a55);
  a55=(a88*a29);
  a63=(a34*a79);
  a55=(a55-a63);
  a25=(a25+a55);
  a55=(a79*a34);
  a63=(a29*a88);
  a55=(a55-a63);
  a55=(a25+a55);
  a63=(a55*a00);
  a82=(a82+a63);
  a85=(a85-a82);
  if (res[0]!=0) res[0][6]=a85;
  a40=(a40*a37);
  a85=(a61*a00);
  a82=(a02*a85);
  a40=(a40+a82);
  a82=(a05*a37);
  a02=(a02*a00);
  a82=(a82+a02);
  a02=(a68*a82);
  a63=(a88*a13);
  a02=(a02+a63);
  a40=(a40-a02);
  a55=(a55*a01);
  a02=(a29*a68);
  a63=(a33*a34);
  a02=(a02-a63);
  a02=(a71+a02);
  a63=(a05*a02);
  a55=(a55-a63);
  a40=(a40-a55);
  if (res[0]!=0) res[0][7]=a40;
  a40=(a61*a37);
  a40=(a40*a00);
  a61=(a61*a58);
  a61=(a61*a01);
  a40=(a40-a61);
  a58=(a58*a03);
  a37=(a37*a85);
  a58=(a58-a37);
  a40=(a40+a58);
  a58=(a88*a36);
  a37=(a34*a82);
  a58=(a58-a37);
  a40=(a40-a58);
  a02=(a02*a00);
  a11=(a11*a01);
  a02=(a02+a11);
  a40=(a40+a02);
  if (res[0]!=0) res[0][8]=a40;
  if (res[0]!=0) res[0][9]=a82;
  if (res[0]!=0) res[0][10]=a36;
  a13=(-a13);
  if (res[0]!=0) res[0][11]=a13;
  a13=(a09*a39);
  a36=(a17*a38);
  a82=(a00*a50);
  a36=(a36+a82);
  a13=(a13+a36);
  a36=(a06*a45);
  a82=(a01*a48);
  a40=(a07*a42);
  a82=(a82-a40);
  a36=(a36+a82);
  a82=(a64*a36);
  a40=(a65*a45);
  a02=(a67*a42);
  a11=(a05*a48);
  a02=(a02+a11);
  a40=(a40+a02);
  a02=(a86*a40);
  a82=(a82-a02);
  a13=(a13+a82);
  a82=(a05*a13);
  a65=(a65*a39);
  a67=(a67*a38);
  a02=9.5878860406628523e-17;
  a41=(a02*a41);
  a67=(a67-a41);
  a65=(a65+a67);
  a09=(a09*a45);
  a17=(a17*a42);
  a48=(a00*a48);
  a17=(a17-a48);
  a09=(a09+a17);
  a17=(a86*a09);
  a48=(a81*a36);
  a17=(a17-a48);
  a65=(a65+a17);
  a17=(a65*a00);
  a82=(a82+a17);
  a86=(a86*a00);
  a17=(a81*a01);
  a86=(a86+a17);
  a17=(a09*a86);
  a48=(a64*a01);
  a69=(a02*a69);
  a48=(a48-a69);
  a69=(a40*a48);
  a17=(a17+a69);
  a82=(a82-a17);
  a17=(a36*a00);
  a69=(a09*a01);
  a17=(a17+a69);
  a69=(a34*a17);
  a42=(a40*a01);
  a45=(a05*a36);
  a42=(a42-a45);
  a45=(a68*a42);
  a69=(a69+a45);
  a82=(a82+a69);
  a69=(a33*a88);
  a45=(a79*a68);
  a69=(a69-a45);
  a69=(a52+a69);
  a45=(a05*a69);
  a67=(a79*a34);
  a41=(a29*a88);
  a67=(a67-a41);
  a67=(a25+a67);
  a41=(a67*a00);
  a45=(a45+a41);
  a82=(a82-a45);
  if (res[0]!=0) res[0][12]=a82;
  a65=(a65*a01);
  a06=(a06*a39);
  a07=(a07*a38);
  a50=(a01*a50);
  a07=(a07+a50);
  a06=(a06-a07);
  a81=(a81*a40);
  a07=(a64*a09);
  a81=(a81-a07);
  a06=(a06+a81);
  a81=(a05*a06);
  a65=(a65-a81);
  a02=(a02*a04);
  a64=(a64*a00);
  a02=(a02+a64);
  a64=(a40*a02);
  a86=(a36*a86);
  a64=(a64+a86);
  a65=(a65+a64);
  a64=(a05*a09);
  a40=(a40*a00);
  a64=(a64+a40);
  a40=(a68*a64);
  a86=(a88*a17);
  a40=(a40+a86);
  a65=(a65-a40);
  a67=(a67*a01);
  a40=(a29*a68);
  a86=(a33*a34);
  a40=(a40-a86);
  a40=(a71+a40);
  a05=(a05*a40);
  a67=(a67-a05);
  a65=(a65-a67);
  if (res[0]!=0) res[0][13]=a65;
  a36=(a36*a48);
  a09=(a09*a02);
  a36=(a36-a09);
  a06=(a06*a00);
  a13=(a13*a01);
  a06=(a06+a13);
  a36=(a36-a06);
  a06=(a88*a42);
  a13=(a34*a64);
  a06=(a06-a13);
  a36=(a36-a06);
  a40=(a40*a00);
  a69=(a69*a01);
  a40=(a40+a69);
  a36=(a36+a40);
  if (res[0]!=0) res[0][14]=a36;
  if (res[0]!=0) res[0][15]=a64;
  if (res[0]!=0) res[0][16]=a42;
  a17=(-a17);
  if (res[0]!=0) res[0][17]=a17;
  a17=(a16*a44);
  a42=(a23*a54);
  a64=(a27*a46);
  a42=(a42+a64);
  a17=(a17+a42);
  a42=(a10*a43);
  a64=(a70*a77);
  a36=(a72*a49);
  a64=(a64-a36);
  a42=(a42+a64);
  a64=(a66*a42);
  a36=(a89*a43);
  a40=(a22*a49);
  a69=(a12*a77);
  a40=(a40+a69);
  a36=(a36+a40);
  a40=(a87*a36);
  a64=(a64-a40);
  a17=(a17+a64);
  a64=(a17*a12);
  a89=(a89*a44);
  a22=(a22*a54);
  a40=(a12*a46);
  a22=(a22+a40);
  a89=(a89+a22);
  a16=(a16*a43);
  a23=(a23*a49);
  a77=(a27*a77);
  a23=(a23+a77);
  a16=(a16+a23);
  a23=(a87*a16);
  a77=(a47*a42);
  a23=(a23-a77);
  a89=(a89+a23);
  a23=(a89*a27);
  a64=(a64-a23);
  a23=(a87*a27);
  a77=(a47*a70);
  a23=(a23-a77);
  a77=(a16*a23);
  a49=(a66*a70);
  a87=(a87*a12);
  a49=(a49-a87);
  a87=(a36*a49);
  a77=(a77-a87);
  a64=(a64+a77);
  a77=(a42*a27);
  a87=(a16*a70);
  a77=(a77-a87);
  a87=(a34*a77);
  a43=(a36*a70);
  a22=(a42*a12);
  a43=(a43-a22);
  a22=(a68*a43);
  a87=(a87-a22);
  a64=(a64-a87);
  a87=(a33*a88);
  a22=(a79*a68);
  a87=(a87-a22);
  a87=(a52+a87);
  a22=(a87*a12);
  a40=(a79*a34);
  a69=(a29*a88);
  a40=(a40-a69);
  a40=(a25+a40);
  a69=(a40*a27);
  a22=(a22-a69);
  a64=(a64-a22);
  if (res[0]!=0) res[0][18]=a64;
  a89=(a89*a70);
  a10=(a10*a44);
  a46=(a70*a46);
  a72=(a72*a54);
  a46=(a46-a72);
  a10=(a10+a46);
  a46=(a47*a36);
  a72=(a66*a16);
  a46=(a46-a72);
  a10=(a10+a46);
  a46=(a10*a12);
  a89=(a89-a46);
  a47=(a47*a12);
  a66=(a66*a27);
  a47=(a47-a66);
  a66=(a36*a47);
  a23=(a42*a23);
  a66=(a66-a23);
  a89=(a89+a66);
  a66=(a16*a12);
  a36=(a36*a27);
  a66=(a66-a36);
  a36=(a68*a66);
  a23=(a88*a77);
  a36=(a36-a23);
  a89=(a89-a36);
  a40=(a40*a70);
  a36=(a29*a68);
  a23=(a33*a34);
  a36=(a36-a23);
  a36=(a71+a36);
  a12=(a36*a12);
  a40=(a40-a12);
  a89=(a89-a40);
  if (res[0]!=0) res[0][19]=a89;
  a10=(a10*a27);
  a17=(a17*a70);
  a10=(a10-a17);
  a42=(a42*a49);
  a16=(a16*a47);
  a42=(a42-a16);
  a10=(a10+a42);
  a42=(a88*a43);
  a16=(a34*a66);
  a42=(a42-a16);
  a10=(a10-a42);
  a36=(a36*a27);
  a87=(a87*a70);
  a36=(a36-a87);
  a10=(a10-a36);
  if (res[0]!=0) res[0][20]=a10;
  if (res[0]!=0) res[0][21]=a66;
  if (res[0]!=0) res[0][22]=a43;
  if (res[0]!=0) res[0][23]=a77;
  a77=(a21*a53);
  a43=(a31*a51);
  a66=(a35*a57);
  a43=(a43+a66);
  a77=(a77+a43);
  a43=(a08*a74);
  a66=(a73*a78);
  a10=(a75*a80);
  a66=(a66+a10);
  a43=(a43+a66);
  a66=(a68*a43);
  a10=(a18*a74);
  a36=(a30*a78);
  a87=(a32*a80);
  a36=(a36+a87);
  a10=(a10+a36);
  a36=(a88*a10);
  a66=(a66-a36);
  a77=(a77+a66);
  a66=(a77*a32);
  a18=(a18*a53);
  a30=(a30*a51);
  a36=(a32*a57);
  a30=(a30+a36);
  a18=(a18+a30);
  a21=(a21*a74);
  a31=(a31*a78);
  a80=(a35*a80);
  a31=(a31+a80);
  a21=(a21+a31);
  a31=(a88*a21);
  a80=(a34*a43);
  a31=(a31-a80);
  a18=(a18+a31);
  a31=(a18*a35);
  a66=(a66-a31);
  a31=(a88*a35);
  a80=(a34*a75);
  a31=(a31-a80);
  a80=(a21*a31);
  a78=(a68*a75);
  a74=(a88*a32);
  a78=(a78-a74);
  a74=(a10*a78);
  a80=(a80-a74);
  a66=(a66+a80);
  a80=(a43*a35);
  a74=(a21*a75);
  a80=(a80-a74);
  a74=(a34*a80);
  a30=(a10*a75);
  a36=(a43*a32);
  a30=(a30-a36);
  a36=(a68*a30);
  a74=(a74-a36);
  a66=(a66-a74);
  a74=(a33*a88);
  a36=(a79*a68);
  a74=(a74-a36);
  a74=(a52+a74);
  a36=(a74*a32);
  a87=(a79*a34);
  a70=(a29*a88);
  a87=(a87-a70);
  a87=(a25+a87);
  a70=(a87*a35);
  a36=(a36-a70);
  a66=(a66-a36);
  if (res[0]!=0) res[0][24]=a66;
  a18=(a18*a75);
  a08=(a08*a53);
  a73=(a73*a51);
  a57=(a75*a57);
  a73=(a73+a57);
  a08=(a08+a73);
  a73=(a34*a10);
  a57=(a68*a21);
  a73=(a73-a57);
  a08=(a08+a73);
  a73=(a08*a32);
  a18=(a18-a73);
  a73=(a34*a32);
  a57=(a68*a35);
  a73=(a73-a57);
  a57=(a10*a73);
  a31=(a43*a31);
  a57=(a57-a31);
  a18=(a18+a57);
  a57=(a21*a32);
  a10=(a10*a35);
  a57=(a57-a10);
  a10=(a68*a57);
  a31=(a88*a80);
  a10=(a10-a31);
  a18=(a18-a10);
  a87=(a87*a75);
  a10=(a29*a68);
  a31=(a33*a34);
  a10=(a10-a31);
  a10=(a71+a10);
  a32=(a10*a32);
  a87=(a87-a32);
  a18=(a18-a87);
  if (res[0]!=0) res[0][25]=a18;
  a08=(a08*a35);
  a77=(a77*a75);
  a08=(a08-a77);
  a43=(a43*a78);
  a21=(a21*a73);
  a43=(a43-a21);
  a08=(a08+a43);
  a43=(a88*a30);
  a21=(a34*a57);
  a43=(a43-a21);
  a08=(a08-a43);
  a10=(a10*a35);
  a74=(a74*a75);
  a10=(a10-a74);
  a08=(a08-a10);
  if (res[0]!=0) res[0][26]=a08;
  if (res[0]!=0) res[0][27]=a57;
  if (res[0]!=0) res[0][28]=a30;
  if (res[0]!=0) res[0][29]=a80;
  a80=(a52*a28);
  a30=(a25*a62);
  a80=(a80-a30);
  a30=(a88*a62);
  a57=(a34*a84);
  a30=(a30-a57);
  a57=(a29*a30);
  a08=(a68*a84);
  a10=(a88*a28);
  a08=(a08-a10);
  a10=(a33*a08);
  a57=(a57-a10);
  a80=(a80+a57);
  a57=(a79*a62);
  a10=(a29*a84);
  a57=(a57-a10);
  a10=(a34*a57);
  a74=(a33*a84);
  a75=(a79*a28);
  a74=(a74-a75);
  a75=(a68*a74);
  a10=(a10-a75);
  a80=(a80-a10);
  a10=(a33*a88);
  a75=(a79*a68);
  a10=(a10-a75);
  a10=(a52+a10);
  a75=(a10*a28);
  a35=(a79*a34);
  a43=(a29*a88);
  a35=(a35-a43);
  a35=(a25+a35);
  a43=(a35*a62);
  a75=(a75-a43);
  a80=(a80-a75);
  if (res[0]!=0) res[0][30]=a80;
  a25=(a25*a84);
  a80=(a71*a28);
  a25=(a25-a80);
  a80=(a34*a28);
  a75=(a68*a62);
  a80=(a80-a75);
  a75=(a33*a80);
  a30=(a79*a30);
  a75=(a75-a30);
  a25=(a25+a75);
  a75=(a29*a28);
  a30=(a33*a62);
  a75=(a75-a30);
  a30=(a68*a75);
  a43=(a88*a57);
  a30=(a30-a43);
  a25=(a25-a30);
  a35=(a35*a84);
  a68=(a29*a68);
  a33=(a33*a34);
  a68=(a68-a33);
  a68=(a71+a68);
  a28=(a68*a28);
  a35=(a35-a28);
  a25=(a25-a35);
  if (res[0]!=0) res[0][31]=a25;
  a71=(a71*a62);
  a52=(a52*a84);
  a71=(a71-a52);
  a79=(a79*a08);
  a29=(a29*a80);
  a79=(a79-a29);
  a71=(a71+a79);
  a88=(a88*a74);
  a34=(a34*a75);
  a88=(a88-a34);
  a71=(a71-a88);
  a68=(a68*a62);
  a10=(a10*a84);
  a68=(a68-a10);
  a71=(a71-a68);
  if (res[0]!=0) res[0][32]=a71;
  if (res[0]!=0) res[0][33]=a75;
  if (res[0]!=0) res[0][34]=a74;
  if (res[0]!=0) res[0][35]=a57;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_Jdot_basic(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_Jdot_basic_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_Jdot_basic_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_Jdot_basic_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_Jdot_basic_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_Jdot_basic_n_in(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_int puma560_Jdot_basic_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_Jdot_basic_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_Jdot_basic_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    case 1: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_Jdot_basic_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "Jdot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_Jdot_basic_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_Jdot_basic_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_Jdot_basic_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_Jdot_basic_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 2*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



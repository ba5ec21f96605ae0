/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_pd_control_jac_xd_est_ ## ID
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
#define casadi_s2 CASADI_PREFIX(s2)
#define casadi_s3 CASADI_PREFIX(s3)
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
CASADI_SYMBOL_EXPORT void puma560_pd_control_jac_xd_est_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {18, 1, 1};
static const casadi_int casadi_s2[3] = {12, 1, 1};
static const casadi_int casadi_s3[3] = {6, 6, 1};

/* puma560_pd_control_jac_xd_est:(q_m[6],xd_est[6],ref[18],gain[12])->(dtau_dxd_est[6x6],dF_dxd_est[6x6],dx_dxd_est[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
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
  a10=arg[3]? arg[3][6] : 0;
  a03=(a03*a10);
  a03=(-a03);
  if (res[0]!=0) res[0][0]=a03;
  a03=NNOSC_M(cos)(a01);
  a22=NNOSC_M(sin)(a07);
  a23=(a03*a22);
  a01=NNOSC_M(sin)(a01);
  a07=NNOSC_M(cos)(a07);
  a24=(a11*a07);
  a25=(a01*a24);
  a23=(a23+a25);
  a25=(a20*a23);
  a26=(a06*a23);
  a27=(a18*a07);
  a27=(a07+a27);
  a28=(a03*a27);
  a29=(a11*a22);
  a30=(a01*a29);
  a28=(a28-a30);
  a30=(a15*a28);
  a26=(a26+a30);
  a30=(a04*a26);
  a25=(a25+a30);
  a28=(a06*a28);
  a23=(a15*a23);
  a28=(a28-a23);
  a23=(a20*a28);
  a25=(a25+a23);
  a25=(a25*a10);
  if (res[0]!=0) res[0][1]=a25;
  a25=(a03*a08);
  a23=(a01*a13);
  a25=(a25-a23);
  a23=NNOSC_M(sin)(a05);
  a30=(a25*a23);
  a31=(a03*a19);
  a32=(a01*a16);
  a31=(a31+a32);
  a05=NNOSC_M(cos)(a05);
  a32=(a31*a05);
  a30=(a30+a32);
  a32=(a04*a30);
  a33=(a25*a05);
  a34=(a31*a23);
  a33=(a33-a34);
  a34=(a20*a33);
  a32=(a32+a34);
  a32=(a32*a10);
  if (res[0]!=0) res[0][2]=a32;
  a32=0.;
  if (res[0]!=0) res[0][3]=a32;
  if (res[0]!=0) res[0][4]=a32;
  if (res[0]!=0) res[0][5]=a32;
  a34=(a08*a02);
  a35=(a13*a09);
  a34=(a34-a35);
  a35=(a20*a34);
  a36=(a06*a34);
  a37=(a16*a09);
  a38=(a19*a02);
  a37=(a37+a38);
  a38=(a15*a37);
  a36=(a36-a38);
  a38=(a04*a36);
  a00=(a00*a09);
  a38=(a38+a00);
  a35=(a35+a38);
  a38=(a11*a09);
  a37=(a06*a37);
  a34=(a15*a34);
  a37=(a37+a34);
  a38=(a38-a37);
  a34=(a20*a38);
  a35=(a35+a34);
  a34=arg[3]? arg[3][7] : 0;
  a35=(a35*a34);
  a35=(-a35);
  if (res[0]!=0) res[0][6]=a35;
  a24=(a03*a24);
  a35=(a01*a22);
  a24=(a24-a35);
  a35=(a20*a24);
  a00=(a06*a24);
  a29=(a03*a29);
  a27=(a01*a27);
  a29=(a29+a27);
  a27=(a15*a29);
  a00=(a00-a27);
  a27=(a04*a00);
  a35=(a35+a27);
  a29=(a06*a29);
  a24=(a15*a24);
  a29=(a29+a24);
  a24=(a20*a29);
  a35=(a35-a24);
  a35=(a35*a34);
  a35=(-a35);
  if (res[0]!=0) res[0][7]=a35;
  a16=(a03*a16);
  a19=(a01*a19);
  a16=(a16-a19);
  a19=(a16*a05);
  a35=(a01*a08);
  a13=(a03*a13);
  a35=(a35+a13);
  a13=(a35*a23);
  a19=(a19-a13);
  a13=(a04*a19);
  a24=(a16*a23);
  a27=(a35*a05);
  a24=(a24+a27);
  a27=(a20*a24);
  a13=(a13-a27);
  a13=(a13*a34);
  a13=(-a13);
  if (res[0]!=0) res[0][8]=a13;
  if (res[0]!=0) res[0][9]=a32;
  if (res[0]!=0) res[0][10]=a32;
  if (res[0]!=0) res[0][11]=a32;
  if (res[0]!=0) res[0][12]=a32;
  a13=(a20*a07);
  a27=(a06*a07);
  a39=(a15*a22);
  a27=(a27-a39);
  a39=(a04*a27);
  a13=(a13+a39);
  a22=(a06*a22);
  a07=(a15*a07);
  a22=(a22+a07);
  a07=(a20*a22);
  a13=(a13-a07);
  a07=arg[3]? arg[3][8] : 0;
  a13=(a13*a07);
  a13=(-a13);
  if (res[0]!=0) res[0][13]=a13;
  a13=(a08*a05);
  a39=(a12*a23);
  a13=(a13-a39);
  a04=(a04*a13);
  a23=(a08*a23);
  a05=(a12*a05);
  a23=(a23+a05);
  a20=(a20*a23);
  a04=(a04-a20);
  a04=(a04*a07);
  a04=(-a04);
  if (res[0]!=0) res[0][14]=a04;
  if (res[0]!=0) res[0][15]=a32;
  if (res[0]!=0) res[0][16]=a32;
  if (res[0]!=0) res[0][17]=a32;
  a04=(a11*a01);
  a20=(a25*a15);
  a05=(a31*a06);
  a20=(a20+a05);
  a04=(a04-a20);
  a05=arg[0]? arg[0][4] : 0;
  a39=NNOSC_M(cos)(a05);
  a40=(a04*a39);
  a25=(a25*a06);
  a31=(a31*a15);
  a25=(a25-a31);
  a31=arg[0]? arg[0][3] : 0;
  a41=NNOSC_M(sin)(a31);
  a42=(a18*a41);
  a42=(a41+a42);
  a43=(a25*a42);
  a44=NNOSC_M(cos)(a31);
  a45=(a11*a44);
  a46=(a20*a45);
  a47=(a01*a44);
  a46=(a46+a47);
  a43=(a43+a46);
  a46=(a11*a39);
  a47=(a43*a46);
  a40=(a40-a47);
  a47=(a25*a44);
  a48=(a11*a41);
  a49=(a20*a48);
  a50=(a01*a41);
  a49=(a49+a50);
  a47=(a47-a49);
  a49=NNOSC_M(sin)(a05);
  a50=(a18*a49);
  a50=(a49+a50);
  a51=(a47*a50);
  a40=(a40-a51);
  a51=(a11*a04);
  a51=(a43+a51);
  a52=(a11*a51);
  a52=(a40+a52);
  a53=arg[0]? arg[0][5] : 0;
  a54=NNOSC_M(cos)(a53);
  a55=(a11*a54);
  a56=(a40*a55);
  a57=(a51*a54);
  a56=(a56-a57);
  a57=(a47*a39);
  a58=(a04*a49);
  a59=(a11*a49);
  a60=(a43*a59);
  a58=(a58-a60);
  a57=(a57+a58);
  a58=NNOSC_M(sin)(a53);
  a60=(a18*a58);
  a60=(a58+a60);
  a61=(a57*a60);
  a56=(a56-a61);
  a61=casadi_sq(a56);
  a62=casadi_sq(a52);
  a61=(a61+a62);
  a62=(a52/a61);
  a63=(a39*a21);
  a64=(a45*a17);
  a65=(a44*a02);
  a64=(a64+a65);
  a65=(a42*a14);
  a64=(a64-a65);
  a65=(a46*a64);
  a63=(a63-a65);
  a14=(a44*a14);
  a17=(a48*a17);
  a02=(a41*a02);
  a17=(a17+a02);
  a14=(a14+a17);
  a17=(a50*a14);
  a63=(a63+a17);
  a17=(a55*a63);
  a02=(a11*a21);
  a02=(a64+a02);
  a65=(a54*a02);
  a17=(a17-a65);
  a21=(a49*a21);
  a64=(a59*a64);
  a21=(a21-a64);
  a14=(a39*a14);
  a21=(a21-a14);
  a14=(a60*a21);
  a17=(a17-a14);
  a14=(a62*a17);
  a61=(a56/a61);
  a64=(a11*a02);
  a64=(a63+a64);
  a65=(a61*a64);
  a14=(a14-a65);
  a65=arg[3]? arg[3][9] : 0;
  a14=(a14*a65);
  a14=(-a14);
  if (res[0]!=0) res[0][18]=a14;
  a14=(a44*a26);
  a66=(a48*a28);
  a14=(a14+a66);
  a66=(a50*a14);
  a67=(a39*a28);
  a68=(a45*a28);
  a26=(a42*a26);
  a68=(a68-a26);
  a26=(a46*a68);
  a67=(a67+a26);
  a66=(a66-a67);
  a67=(a55*a66);
  a26=(a11*a28);
  a26=(a68-a26);
  a69=(a54*a26);
  a67=(a67-a69);
  a14=(a39*a14);
  a28=(a49*a28);
  a68=(a59*a68);
  a28=(a28+a68);
  a14=(a14+a28);
  a28=(a60*a14);
  a67=(a67+a28);
  a28=(a62*a67);
  a68=(a11*a26);
  a68=(a66+a68);
  a69=(a61*a68);
  a28=(a28-a69);
  a28=(a28*a65);
  a28=(-a28);
  if (res[0]!=0) res[0][19]=a28;
  a28=(a44*a30);
  a69=(a48*a33);
  a28=(a28+a69);
  a69=(a50*a28);
  a70=(a39*a33);
  a71=(a45*a33);
  a30=(a42*a30);
  a71=(a71-a30);
  a30=(a46*a71);
  a70=(a70+a30);
  a69=(a69-a70);
  a70=(a55*a69);
  a30=(a11*a33);
  a30=(a71-a30);
  a72=(a54*a30);
  a70=(a70-a72);
  a28=(a39*a28);
  a33=(a49*a33);
  a71=(a59*a71);
  a33=(a33+a71);
  a28=(a28+a33);
  a33=(a60*a28);
  a70=(a70+a33);
  a33=(a62*a70);
  a71=(a11*a30);
  a71=(a69+a71);
  a72=(a61*a71);
  a33=(a33-a72);
  a33=(a33*a65);
  a33=(-a33);
  if (res[0]!=0) res[0][20]=a33;
  a33=NNOSC_M(sin)(a31);
  a72=(a25*a33);
  a31=NNOSC_M(cos)(a31);
  a73=(a11*a31);
  a74=(a20*a73);
  a75=(a01*a31);
  a74=(a74+a75);
  a72=(a72+a74);
  a74=(a50*a72);
  a75=(a18*a31);
  a75=(a31+a75);
  a25=(a25*a75);
  a76=(a11*a33);
  a20=(a20*a76);
  a01=(a01*a33);
  a20=(a20+a01);
  a25=(a25-a20);
  a20=(a46*a25);
  a74=(a74-a20);
  a20=(a55*a74);
  a01=(a54*a25);
  a20=(a20-a01);
  a72=(a39*a72);
  a01=(a59*a25);
  a72=(a72+a01);
  a01=(a60*a72);
  a20=(a20+a01);
  a01=(a62*a20);
  a77=(a11*a25);
  a77=(a74+a77);
  a78=(a61*a77);
  a01=(a01-a78);
  a01=(a01*a65);
  a01=(-a01);
  if (res[0]!=0) res[0][21]=a01;
  a01=NNOSC_M(sin)(a05);
  a78=(a11*a01);
  a79=(a43*a78);
  a80=(a04*a01);
  a79=(a79-a80);
  a05=NNOSC_M(cos)(a05);
  a80=(a18*a05);
  a80=(a05+a80);
  a81=(a47*a80);
  a79=(a79-a81);
  a55=(a55*a79);
  a04=(a04*a05);
  a81=(a11*a05);
  a43=(a43*a81);
  a04=(a04-a43);
  a47=(a47*a01);
  a04=(a04-a47);
  a60=(a60*a04);
  a55=(a55-a60);
  a60=(a62*a55);
  a61=(a61*a79);
  a60=(a60-a61);
  a60=(a60*a65);
  a60=(-a60);
  if (res[0]!=0) res[0][22]=a60;
  a60=NNOSC_M(sin)(a53);
  a61=(a51*a60);
  a47=(a11*a60);
  a47=(a40*a47);
  a61=(a61-a47);
  a53=NNOSC_M(cos)(a53);
  a47=(a18*a53);
  a47=(a53+a47);
  a47=(a57*a47);
  a61=(a61-a47);
  a62=(a62*a61);
  a62=(a62*a65);
  a62=(-a62);
  if (res[0]!=0) res[0][23]=a62;
  a62=(a57*a54);
  a47=(a11*a58);
  a43=(a40*a47);
  a82=(a51*a58);
  a43=(a43-a82);
  a62=(a62+a43);
  a43=casadi_sq(a62);
  a82=casadi_sq(a56);
  a83=casadi_sq(a52);
  a82=(a82+a83);
  a43=(a43+a82);
  a62=(a62/a43);
  a56=(((casadi_real)2.)*a56);
  a17=(a56*a17);
  a52=(((casadi_real)2.)*a52);
  a64=(a52*a64);
  a17=(a17+a64);
  a82=NNOSC_M(sqrt)(a82);
  a64=(((casadi_real)2.)*a82);
  a17=(a17/a64);
  a17=(a62*a17);
  a82=(a82/a43);
  a21=(a54*a21);
  a63=(a47*a63);
  a02=(a58*a02);
  a63=(a63-a02);
  a21=(a21+a63);
  a21=(a82*a21);
  a17=(a17-a21);
  a21=arg[3]? arg[3][10] : 0;
  a17=(a17*a21);
  a17=(-a17);
  if (res[0]!=0) res[0][24]=a17;
  a67=(a56*a67);
  a68=(a52*a68);
  a67=(a67+a68);
  a67=(a67/a64);
  a67=(a62*a67);
  a66=(a47*a66);
  a26=(a58*a26);
  a66=(a66-a26);
  a14=(a54*a14);
  a66=(a66-a14);
  a66=(a82*a66);
  a67=(a67-a66);
  a67=(a67*a21);
  a67=(-a67);
  if (res[0]!=0) res[0][25]=a67;
  a70=(a56*a70);
  a71=(a52*a71);
  a70=(a70+a71);
  a70=(a70/a64);
  a70=(a62*a70);
  a69=(a47*a69);
  a30=(a58*a30);
  a69=(a69-a30);
  a28=(a54*a28);
  a69=(a69-a28);
  a69=(a82*a69);
  a70=(a70-a69);
  a70=(a70*a21);
  a70=(-a70);
  if (res[0]!=0) res[0][26]=a70;
  a20=(a56*a20);
  a77=(a52*a77);
  a20=(a20+a77);
  a20=(a20/a64);
  a20=(a62*a20);
  a74=(a47*a74);
  a25=(a58*a25);
  a74=(a74-a25);
  a72=(a54*a72);
  a74=(a74-a72);
  a74=(a82*a74);
  a20=(a20-a74);
  a20=(a20*a21);
  a20=(-a20);
  if (res[0]!=0) res[0][27]=a20;
  a55=(a56*a55);
  a52=(a52*a79);
  a55=(a55+a52);
  a55=(a55/a64);
  a55=(a62*a55);
  a04=(a54*a04);
  a79=(a47*a79);
  a04=(a04+a79);
  a04=(a82*a04);
  a55=(a55-a04);
  a55=(a55*a21);
  a55=(-a55);
  if (res[0]!=0) res[0][28]=a55;
  a56=(a56*a61);
  a56=(a56/a64);
  a62=(a62*a56);
  a56=(a11*a53);
  a40=(a40*a56);
  a51=(a51*a53);
  a40=(a40-a51);
  a57=(a57*a60);
  a40=(a40-a57);
  a82=(a82*a40);
  a62=(a62-a82);
  a62=(a62*a21);
  a62=(-a62);
  if (res[0]!=0) res[0][29]=a62;
  a62=(a12*a06);
  a82=(a08*a15);
  a62=(a62+a82);
  a82=(a62*a44);
  a08=(a08*a06);
  a12=(a12*a15);
  a08=(a08-a12);
  a12=(a08*a48);
  a40=(a11*a41);
  a12=(a12-a40);
  a82=(a82+a12);
  a12=(a82*a39);
  a40=(a08*a45);
  a57=(a11*a44);
  a40=(a40-a57);
  a57=(a62*a42);
  a40=(a40-a57);
  a57=(a40*a59);
  a18=(a08+a18);
  a51=(a18*a49);
  a57=(a57+a51);
  a12=(a12+a57);
  a57=(a12*a54);
  a51=(a40*a46);
  a64=(a18*a39);
  a51=(a51+a64);
  a64=(a82*a50);
  a51=(a51-a64);
  a64=(a51*a47);
  a61=(a11*a18);
  a61=(a61-a40);
  a55=(a61*a58);
  a64=(a64-a55);
  a57=(a57+a64);
  a64=(a35*a06);
  a55=(a16*a15);
  a64=(a64+a55);
  a55=(a64*a44);
  a16=(a16*a06);
  a35=(a35*a15);
  a16=(a16-a35);
  a35=(a16*a48);
  a15=(a03*a41);
  a35=(a35+a15);
  a55=(a55+a35);
  a35=(a55*a39);
  a15=(a16*a45);
  a06=(a03*a44);
  a15=(a15+a06);
  a06=(a64*a42);
  a15=(a15-a06);
  a06=(a15*a59);
  a04=(a11*a03);
  a04=(a16-a04);
  a79=(a04*a49);
  a06=(a06+a79);
  a35=(a35+a06);
  a06=(a35*a54);
  a79=(a15*a46);
  a52=(a04*a39);
  a79=(a79+a52);
  a52=(a55*a50);
  a79=(a79-a52);
  a52=(a79*a47);
  a20=(a11*a04);
  a20=(a20-a15);
  a74=(a20*a58);
  a52=(a52-a74);
  a06=(a06+a52);
  a52=casadi_sq(a06);
  a74=casadi_sq(a57);
  a52=(a52+a74);
  a57=(a57/a52);
  a74=(a44*a36);
  a72=(a48*a37);
  a41=(a41*a09);
  a72=(a72+a41);
  a74=(a74-a72);
  a72=(a39*a74);
  a41=(a49*a38);
  a37=(a45*a37);
  a09=(a44*a09);
  a37=(a37+a09);
  a36=(a42*a36);
  a37=(a37+a36);
  a36=(a59*a37);
  a41=(a41-a36);
  a72=(a72+a41);
  a72=(a54*a72);
  a41=(a39*a38);
  a36=(a46*a37);
  a41=(a41-a36);
  a74=(a50*a74);
  a41=(a41-a74);
  a41=(a47*a41);
  a38=(a11*a38);
  a38=(a38+a37);
  a38=(a58*a38);
  a41=(a41-a38);
  a72=(a72+a41);
  a72=(a57*a72);
  a41=arg[3]? arg[3][11] : 0;
  a72=(a72*a41);
  if (res[0]!=0) res[0][30]=a72;
  a06=(a06/a52);
  a52=(a44*a27);
  a72=(a48*a22);
  a52=(a52-a72);
  a72=(a39*a52);
  a38=(a45*a22);
  a27=(a42*a27);
  a38=(a38+a27);
  a27=(a59*a38);
  a37=(a49*a22);
  a27=(a27+a37);
  a72=(a72-a27);
  a72=(a54*a72);
  a27=(a46*a38);
  a37=(a39*a22);
  a27=(a27+a37);
  a52=(a50*a52);
  a27=(a27+a52);
  a27=(a47*a27);
  a22=(a11*a22);
  a38=(a38-a22);
  a38=(a58*a38);
  a27=(a27+a38);
  a72=(a72-a27);
  a72=(a06*a72);
  a27=(a44*a00);
  a38=(a48*a29);
  a27=(a27-a38);
  a38=(a39*a27);
  a22=(a45*a29);
  a00=(a42*a00);
  a22=(a22+a00);
  a00=(a59*a22);
  a52=(a49*a29);
  a00=(a00+a52);
  a38=(a38-a00);
  a38=(a54*a38);
  a00=(a46*a22);
  a52=(a39*a29);
  a00=(a00+a52);
  a27=(a50*a27);
  a00=(a00+a27);
  a00=(a47*a00);
  a29=(a11*a29);
  a22=(a22-a29);
  a22=(a58*a22);
  a00=(a00+a22);
  a38=(a38-a00);
  a38=(a57*a38);
  a72=(a72-a38);
  a72=(a72*a41);
  a72=(-a72);
  if (res[0]!=0) res[0][31]=a72;
  a72=(a44*a13);
  a38=(a48*a23);
  a72=(a72-a38);
  a38=(a39*a72);
  a00=(a45*a23);
  a13=(a42*a13);
  a00=(a00+a13);
  a13=(a59*a00);
  a22=(a49*a23);
  a13=(a13+a22);
  a38=(a38-a13);
  a38=(a54*a38);
  a13=(a46*a00);
  a22=(a39*a23);
  a13=(a13+a22);
  a72=(a50*a72);
  a13=(a13+a72);
  a13=(a47*a13);
  a23=(a11*a23);
  a00=(a00-a23);
  a00=(a58*a00);
  a13=(a13+a00);
  a38=(a38-a13);
  a38=(a06*a38);
  a44=(a44*a19);
  a48=(a48*a24);
  a44=(a44-a48);
  a48=(a39*a44);
  a45=(a45*a24);
  a42=(a42*a19);
  a45=(a45+a42);
  a42=(a59*a45);
  a49=(a49*a24);
  a42=(a42+a49);
  a48=(a48-a42);
  a48=(a54*a48);
  a42=(a46*a45);
  a49=(a39*a24);
  a42=(a42+a49);
  a44=(a50*a44);
  a42=(a42+a44);
  a42=(a47*a42);
  a24=(a11*a24);
  a45=(a45-a24);
  a45=(a58*a45);
  a42=(a42+a45);
  a48=(a48-a42);
  a48=(a57*a48);
  a38=(a38-a48);
  a38=(a38*a41);
  a38=(-a38);
  if (res[0]!=0) res[0][32]=a38;
  a38=(a08*a73);
  a48=(a11*a31);
  a38=(a38-a48);
  a48=(a62*a33);
  a38=(a38-a48);
  a48=(a39*a38);
  a11=(a11*a33);
  a08=(a08*a76);
  a11=(a11-a08);
  a62=(a62*a75);
  a11=(a11-a62);
  a62=(a59*a11);
  a48=(a48+a62);
  a48=(a54*a48);
  a62=(a46*a11);
  a38=(a50*a38);
  a62=(a62-a38);
  a62=(a47*a62);
  a11=(a58*a11);
  a62=(a62+a11);
  a48=(a48+a62);
  a48=(a06*a48);
  a73=(a16*a73);
  a31=(a03*a31);
  a73=(a73+a31);
  a31=(a64*a33);
  a73=(a73-a31);
  a39=(a39*a73);
  a16=(a16*a76);
  a03=(a03*a33);
  a16=(a16+a03);
  a64=(a64*a75);
  a16=(a16+a64);
  a59=(a59*a16);
  a39=(a39-a59);
  a39=(a54*a39);
  a46=(a46*a16);
  a50=(a50*a73);
  a46=(a46+a50);
  a46=(a47*a46);
  a58=(a58*a16);
  a46=(a46+a58);
  a39=(a39-a46);
  a39=(a57*a39);
  a48=(a48-a39);
  a48=(a48*a41);
  a48=(-a48);
  if (res[0]!=0) res[0][33]=a48;
  a48=(a40*a81);
  a39=(a18*a05);
  a48=(a48+a39);
  a39=(a82*a01);
  a48=(a48-a39);
  a48=(a54*a48);
  a40=(a40*a78);
  a18=(a18*a01);
  a40=(a40+a18);
  a82=(a82*a80);
  a40=(a40+a82);
  a40=(a47*a40);
  a48=(a48-a40);
  a48=(a06*a48);
  a81=(a15*a81);
  a05=(a04*a05);
  a81=(a81+a05);
  a05=(a55*a01);
  a81=(a81-a05);
  a54=(a54*a81);
  a15=(a15*a78);
  a04=(a04*a01);
  a15=(a15+a04);
  a55=(a55*a80);
  a15=(a15+a55);
  a47=(a47*a15);
  a54=(a54-a47);
  a54=(a57*a54);
  a48=(a48-a54);
  a48=(a48*a41);
  a48=(-a48);
  if (res[0]!=0) res[0][34]=a48;
  a51=(a51*a56);
  a61=(a61*a53);
  a51=(a51-a61);
  a12=(a12*a60);
  a51=(a51-a12);
  a06=(a06*a51);
  a79=(a79*a56);
  a20=(a20*a53);
  a79=(a79-a20);
  a35=(a35*a60);
  a79=(a79-a35);
  a57=(a57*a79);
  a06=(a06-a57);
  a06=(a06*a41);
  a06=(-a06);
  if (res[0]!=0) res[0][35]=a06;
  a10=(-a10);
  if (res[1]!=0) res[1][0]=a10;
  if (res[1]!=0) res[1][1]=a32;
  if (res[1]!=0) res[1][2]=a32;
  if (res[1]!=0) res[1][3]=a32;
  if (res[1]!=0) res[1][4]=a32;
  if (res[1]!=0) res[1][5]=a32;
  if (res[1]!=0) res[1][6]=a32;
  a34=(-a34);
  if (res[1]!=0) res[1][7]=a34;
  if (res[1]!=0) res[1][8]=a32;
  if (res[1]!=0) res[1][9]=a32;
  if (res[1]!=0) res[1][10]=a32;
  if (res[1]!=0) res[1][11]=a32;
  if (res[1]!=0) res[1][12]=a32;
  if (res[1]!=0) res[1][13]=a32;
  a07=(-a07);
  if (res[1]!=0) res[1][14]=a07;
  if (res[1]!=0) res[1][15]=a32;
  if (res[1]!=0) res[1][16]=a32;
  if (res[1]!=0) res[1][17]=a32;
  if (res[1]!=0) res[1][18]=a32;
  if (res[1]!=0) res[1][19]=a32;
  if (res[1]!=0) res[1][20]=a32;
  a65=(-a65);
  if (res[1]!=0) res[1][21]=a65;
  if (res[1]!=0) res[1][22]=a32;
  if (res[1]!=0) res[1][23]=a32;
  if (res[1]!=0) res[1][24]=a32;
  if (res[1]!=0) res[1][25]=a32;
  if (res[1]!=0) res[1][26]=a32;
  if (res[1]!=0) res[1][27]=a32;
  a21=(-a21);
  if (res[1]!=0) res[1][28]=a21;
  if (res[1]!=0) res[1][29]=a32;
  if (res[1]!=0) res[1][30]=a32;
  if (res[1]!=0) res[1][31]=a32;
  if (res[1]!=0) res[1][32]=a32;
  if (res[1]!=0) res[1][33]=a32;
  if (res[1]!=0) res[1][34]=a32;
  a41=(-a41);
  if (res[1]!=0) res[1][35]=a41;
  if (res[2]!=0) res[2][0]=a32;
  if (res[2]!=0) res[2][1]=a32;
  if (res[2]!=0) res[2][2]=a32;
  if (res[2]!=0) res[2][3]=a32;
  if (res[2]!=0) res[2][4]=a32;
  if (res[2]!=0) res[2][5]=a32;
  if (res[2]!=0) res[2][6]=a32;
  if (res[2]!=0) res[2][7]=a32;
  if (res[2]!=0) res[2][8]=a32;
  if (res[2]!=0) res[2][9]=a32;
  if (res[2]!=0) res[2][10]=a32;
  if (res[2]!=0) res[2][11]=a32;
  if (res[2]!=0) res[2][12]=a32;
  if (res[2]!=0) res[2][13]=a32;
  if (res[2]!=0) res[2][14]=a32;
  if (res[2]!=0) res[2][15]=a32;
  if (res[2]!=0) res[2][16]=a32;
  if (res[2]!=0) res[2][17]=a32;
  if (res[2]!=0) res[2][18]=a32;
  if (res[2]!=0) res[2][19]=a32;
  if (res[2]!=0) res[2][20]=a32;
  if (res[2]!=0) res[2][21]=a32;
  if (res[2]!=0) res[2][22]=a32;
  if (res[2]!=0) res[2][23]=a32;
  if (res[2]!=0) res[2][24]=a32;
  if (res[2]!=0) res[2][25]=a32;
  if (res[2]!=0) res[2][26]=a32;
  if (res[2]!=0) res[2][27]=a32;
  if (res[2]!=0) res[2][28]=a32;
  if (res[2]!=0) res[2][29]=a32;
  if (res[2]!=0) res[2][30]=a32;
  if (res[2]!=0) res[2][31]=a32;
  if (res[2]!=0) res[2][32]=a32;
  if (res[2]!=0) res[2][33]=a32;
  if (res[2]!=0) res[2][34]=a32;
  if (res[2]!=0) res[2][35]=a32;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_pd_control_jac_xd_est_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_pd_control_jac_xd_est_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_pd_control_jac_xd_est_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_pd_control_jac_xd_est_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int puma560_pd_control_jac_xd_est_n_out(void) { return 3;}

CASADI_SYMBOL_EXPORT casadi_real puma560_pd_control_jac_xd_est_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pd_control_jac_xd_est_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q_m";
    case 1: return "xd_est";
    case 2: return "ref";
    case 3: return "gain";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pd_control_jac_xd_est_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "dtau_dxd_est";
    case 1: return "dF_dxd_est";
    case 2: return "dx_dxd_est";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pd_control_jac_xd_est_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s0;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pd_control_jac_xd_est_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s3;
    case 1: return casadi_s3;
    case 2: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 3;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pd_control_jac_xd_est_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 3*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_g_ ## ID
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
#define casadi_f1 CASADI_PREFIX(f1)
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
CASADI_SYMBOL_EXPORT void puma560_g_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_g_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_g_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_g:(q[6])->(g[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46;
  a00=arg[0]? arg[0][1] : 0;
  a01=NNOSC_M(sin)(a00);
  a02=2.2741009075843973e-16;
  a03=3.8832884999999997e+01;
  a00=NNOSC_M(cos)(a00);
  a04=(a03*a00);
  a02=(a02-a04);
  a04=arg[0]? arg[0][2] : 0;
  a05=NNOSC_M(cos)(a04);
  a06=7.3189454496969129e-16;
  a07=7.8791999999999995e-01;
  a08=9.8100000000000005e+00;
  a09=(a08*a00);
  a10=(a05*a09);
  a04=NNOSC_M(sin)(a04);
  a08=(a08*a01);
  a11=(a04*a08);
  a10=(a10-a11);
  a11=(a07*a10);
  a06=(a06-a11);
  a11=arg[0]? arg[0][3] : 0;
  a12=NNOSC_M(cos)(a11);
  a13=9.5399985653578775e-19;
  a14=4.8367034251363289e-31;
  a14=(a10+a14);
  a15=(a13*a14);
  a16=3.6965599999999993e-01;
  a17=2.2204460492503131e-16;
  a18=(a17*a12);
  a19=(a18*a10);
  a20=2.1782575743145572e-15;
  a21=(a20*a12);
  a19=(a19-a21);
  a11=NNOSC_M(sin)(a11);
  a21=4.9303806576313238e-32;
  a22=(a21*a11);
  a22=(a11+a22);
  a08=(a05*a08);
  a09=(a04*a09);
  a08=(a08+a09);
  a09=(a22*a08);
  a19=(a19-a09);
  a09=(a16*a19);
  a15=(a15-a09);
  a09=arg[0]? arg[0][4] : 0;
  a23=NNOSC_M(cos)(a09);
  a24=arg[0]? arg[0][5] : 0;
  a25=NNOSC_M(cos)(a24);
  a26=2.8799999999999976e-03;
  a27=(a17*a25);
  a28=(a17*a23);
  a29=(a28*a19);
  a30=(a23*a14);
  a29=(a29+a30);
  a09=NNOSC_M(sin)(a09);
  a30=(a21*a09);
  a30=(a09+a30);
  a31=(a12*a08);
  a32=(a17*a11);
  a33=(a32*a10);
  a20=(a20*a11);
  a33=(a33-a20);
  a31=(a31+a33);
  a33=(a30*a31);
  a29=(a29-a33);
  a33=(a27*a29);
  a20=(a17*a14);
  a20=(a20-a19);
  a34=(a25*a20);
  a33=(a33-a34);
  a24=NNOSC_M(sin)(a24);
  a21=(a21*a24);
  a21=(a24+a21);
  a34=(a23*a31);
  a35=(a17*a09);
  a36=(a35*a19);
  a37=(a09*a14);
  a36=(a36+a37);
  a34=(a34+a36);
  a36=(a21*a34);
  a33=(a33-a36);
  a36=(a26*a33);
  a37=(a25*a36);
  a38=(a25*a34);
  a39=(a17*a24);
  a40=(a39*a29);
  a41=(a24*a20);
  a40=(a40-a41);
  a38=(a38+a40);
  a26=(a26*a38);
  a40=(a21*a26);
  a37=(a37+a40);
  a40=(a23*a37);
  a41=(a27*a26);
  a42=(a39*a36);
  a41=(a41-a42);
  a42=(a30*a41);
  a40=(a40+a42);
  a42=4.3180000000000002e-01;
  a43=3.4000000000000002e-01;
  a34=(a43*a34);
  a44=8.9999999999999997e-02;
  a38=(a44*a38);
  a45=(a25*a38);
  a33=(a44*a33);
  a21=(a21*a33);
  a45=(a45-a21);
  a34=(a34+a45);
  a45=(a35*a34);
  a21=(a43*a29);
  a39=(a39*a38);
  a27=(a27*a33);
  a46=(a17*a20);
  a29=(a29+a46);
  a44=(a44*a29);
  a27=(a27+a44);
  a39=(a39+a27);
  a21=(a21+a39);
  a39=(a28*a21);
  a43=(a43*a20);
  a20=1.9984014443252817e-17;
  a20=(a20*a29);
  a33=(a25*a33);
  a20=(a20-a33);
  a38=(a24*a38);
  a20=(a20-a38);
  a43=(a43+a20);
  a39=(a39-a43);
  a45=(a45+a39);
  a39=(a42*a45);
  a40=(a40+a39);
  a15=(a15-a40);
  a40=(a12*a15);
  a16=(a16*a31);
  a28=(a28*a41);
  a24=(a24*a36);
  a25=(a25*a26);
  a24=(a24-a25);
  a28=(a28-a24);
  a35=(a35*a37);
  a28=(a28-a35);
  a35=(a23*a34);
  a30=(a30*a21);
  a35=(a35-a30);
  a30=(a42*a35);
  a28=(a28+a30);
  a16=(a16+a28);
  a28=(a22*a16);
  a40=(a40-a28);
  a28=1.5004999999999999e-01;
  a30=8.1999999999999995e-01;
  a25=(a30*a31);
  a25=(a25+a35);
  a35=(a32*a25);
  a19=(a30*a19);
  a19=(a19+a45);
  a45=(a18*a19);
  a30=(a30*a14);
  a34=(a09*a34);
  a21=(a23*a21);
  a43=(a17*a43);
  a21=(a21+a43);
  a34=(a34+a21);
  a30=(a30+a34);
  a45=(a45+a30);
  a35=(a35+a45);
  a45=(a28*a35);
  a40=(a40-a45);
  a06=(a06+a40);
  a40=(a05*a06);
  a07=(a07*a08);
  a32=(a32*a15);
  a18=(a18*a16);
  a23=(a23*a41);
  a41=(a17*a24);
  a23=(a23+a41);
  a09=(a09*a37);
  a23=(a23-a09);
  a13=(a13*a31);
  a23=(a23-a13);
  a18=(a18+a23);
  a32=(a32+a18);
  a18=(a12*a25);
  a22=(a22*a19);
  a18=(a18-a22);
  a28=(a28*a18);
  a22=2.0299999999999999e-02;
  a30=(a17*a30);
  a19=(a12*a19);
  a30=(a30-a19);
  a25=(a11*a25);
  a30=(a30-a25);
  a25=(a22*a30);
  a28=(a28-a25);
  a32=(a32+a28);
  a07=(a07+a32);
  a32=(a04*a07);
  a40=(a40-a32);
  a02=(a02+a40);
  a02=(a01*a02);
  a03=(a03*a01);
  a40=2.5773143619289839e-15;
  a03=(a03-a40);
  a06=(a04*a06);
  a07=(a05*a07);
  a06=(a06+a07);
  a07=1.0455636356709874e-14;
  a07=(a07+a30);
  a07=(a42*a07);
  a06=(a06-a07);
  a03=(a03+a06);
  a03=(a00*a03);
  a06=1.1607192000000000e+01;
  a06=(a06*a00);
  a00=1.0241639999999999e+00;
  a00=(a00*a01);
  a06=(a06-a00);
  a00=(a17*a23);
  a12=(a12*a16);
  a00=(a00-a12);
  a11=(a11*a15);
  a00=(a00-a11);
  a22=(a22*a35);
  a00=(a00+a22);
  a22=3.3600000000000002e-01;
  a22=(a22*a08);
  a00=(a00-a22);
  a22=4.7999999999999998e+00;
  a08=(a22*a08);
  a08=(a08+a18);
  a04=(a04*a08);
  a22=(a22*a10);
  a22=(a22+a35);
  a05=(a05*a22);
  a04=(a04+a05);
  a42=(a42*a04);
  a42=(a00+a42);
  a06=(a06+a42);
  a17=(a17*a06);
  a03=(a03+a17);
  a02=(a02+a03);
  if (res[0]!=0) res[0][0]=a02;
  if (res[0]!=0) res[0][1]=a06;
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a23;
  if (res[0]!=0) res[0][4]=a24;
  a24=0.;
  if (res[0]!=0) res[0][5]=a24;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_g(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_g_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_g_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_g_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_g_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_g_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_g_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_g_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_g_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_g_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "g";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_g_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_g_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_g_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_g_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}

/* puma560_g_jac_q:(q[6])->(dg_dq[6x6]) */
static int casadi_f1(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52, a53, a54, a55, a56, a57, a58, a59;
  casadi_real a60, a61, a62, a63, a64, a65, a66, a67, a68, a69, a70, a71;
  casadi_real a72, a73, a74, a75, a76, a77, a78, a79, a80, a81, a82, a83;
  casadi_real a84, a85, a86, a87, a88, a89, a90;
  a00=0.;
  if (res[0]!=0) res[0][0]=a00;
  if (res[0]!=0) res[0][1]=a00;
  if (res[0]!=0) res[0][2]=a00;
  if (res[0]!=0) res[0][3]=a00;
  if (res[0]!=0) res[0][4]=a00;
  if (res[0]!=0) res[0][5]=a00;
  a01=2.2741009075843973e-16;
  a02=3.8832884999999997e+01;
  a03=arg[0]? arg[0][1] : 0;
  a04=NNOSC_M(cos)(a03);
  a05=(a02*a04);
  a01=(a01-a05);
  a05=arg[0]? arg[0][2] : 0;
  a06=NNOSC_M(cos)(a05);
  a07=7.3189454496969129e-16;
  a08=7.8791999999999995e-01;
  a09=9.8100000000000005e+00;
  a10=(a09*a04);
  a11=(a06*a10);
  a12=NNOSC_M(sin)(a05);
  a13=NNOSC_M(sin)(a03);
  a14=(a09*a13);
  a15=(a12*a14);
  a11=(a11-a15);
  a15=(a08*a11);
  a07=(a07-a15);
  a15=arg[0]? arg[0][3] : 0;
  a16=NNOSC_M(cos)(a15);
  a17=9.5399985653578775e-19;
  a18=4.8367034251363289e-31;
  a18=(a11+a18);
  a19=(a17*a18);
  a20=3.6965599999999993e-01;
  a21=2.2204460492503131e-16;
  a22=(a21*a16);
  a23=(a22*a11);
  a24=2.1782575743145572e-15;
  a25=(a24*a16);
  a23=(a23-a25);
  a25=NNOSC_M(sin)(a15);
  a26=4.9303806576313238e-32;
  a27=(a26*a25);
  a27=(a25+a27);
  a28=(a06*a14);
  a29=(a12*a10);
  a28=(a28+a29);
  a29=(a27*a28);
  a23=(a23-a29);
  a29=(a20*a23);
  a19=(a19-a29);
  a29=arg[0]? arg[0][4] : 0;
  a30=NNOSC_M(cos)(a29);
  a31=arg[0]? arg[0][5] : 0;
  a32=NNOSC_M(cos)(a31);
  a33=2.8799999999999976e-03;
  a34=(a21*a32);
  a35=(a21*a30);
  a36=(a35*a23);
  a37=(a30*a18);
  a36=(a36+a37);
  a37=NNOSC_M(sin)(a29);
  a38=(a26*a37);
  a38=(a37+a38);
  a39=(a16*a28);
  a40=(a21*a25);
  a41=(a40*a11);
  a42=(a24*a25);
  a41=(a41-a42);
  a39=(a39+a41);
  a41=(a38*a39);
  a36=(a36-a41);
  a41=(a34*a36);
  a42=(a21*a18);
  a42=(a42-a23);
  a43=(a32*a42);
  a41=(a41-a43);
  a43=NNOSC_M(sin)(a31);
  a44=(a26*a43);
  a44=(a43+a44);
  a45=(a30*a39);
  a46=(a21*a37);
  a47=(a46*a23);
  a48=(a37*a18);
  a47=(a47+a48);
  a45=(a45+a47);
  a47=(a44*a45);
  a41=(a41-a47);
  a47=(a33*a41);
  a48=(a32*a47);
  a49=(a32*a45);
  a50=(a21*a43);
  a51=(a50*a36);
  a52=(a43*a42);
  a51=(a51-a52);
  a49=(a49+a51);
  a51=(a33*a49);
  a52=(a44*a51);
  a48=(a48+a52);
  a52=(a30*a48);
  a53=(a34*a51);
  a54=(a50*a47);
  a53=(a53-a54);
  a54=(a38*a53);
  a52=(a52+a54);
  a54=4.3180000000000002e-01;
  a55=3.4000000000000002e-01;
  a56=(a55*a45);
  a57=8.9999999999999997e-02;
  a49=(a57*a49);
  a58=(a32*a49);
  a41=(a57*a41);
  a59=(a44*a41);
  a58=(a58-a59);
  a56=(a56+a58);
  a58=(a46*a56);
  a59=(a55*a36);
  a60=(a50*a49);
  a61=(a34*a41);
  a62=(a21*a42);
  a62=(a36+a62);
  a63=(a57*a62);
  a61=(a61+a63);
  a60=(a60+a61);
  a59=(a59+a60);
  a60=(a35*a59);
  a61=(a55*a42);
  a63=1.9984014443252817e-17;
  a62=(a63*a62);
  a64=(a32*a41);
  a62=(a62-a64);
  a64=(a43*a49);
  a62=(a62-a64);
  a61=(a61+a62);
  a60=(a60-a61);
  a58=(a58+a60);
  a60=(a54*a58);
  a52=(a52+a60);
  a19=(a19-a52);
  a52=(a16*a19);
  a60=(a20*a39);
  a62=(a35*a53);
  a64=(a43*a47);
  a65=(a32*a51);
  a64=(a64-a65);
  a62=(a62-a64);
  a65=(a46*a48);
  a62=(a62-a65);
  a65=(a30*a56);
  a66=(a38*a59);
  a65=(a65-a66);
  a66=(a54*a65);
  a62=(a62+a66);
  a60=(a60+a62);
  a62=(a27*a60);
  a52=(a52-a62);
  a62=1.5004999999999999e-01;
  a66=8.1999999999999995e-01;
  a67=(a66*a39);
  a67=(a67+a65);
  a65=(a40*a67);
  a68=(a66*a23);
  a68=(a68+a58);
  a58=(a22*a68);
  a69=(a66*a18);
  a70=(a37*a56);
  a71=(a30*a59);
  a61=(a21*a61);
  a71=(a71+a61);
  a70=(a70+a71);
  a69=(a69+a70);
  a58=(a58+a69);
  a65=(a65+a58);
  a58=(a62*a65);
  a52=(a52-a58);
  a07=(a07+a52);
  a52=(a06*a07);
  a58=(a08*a28);
  a70=(a40*a19);
  a71=(a22*a60);
  a61=(a30*a53);
  a64=(a21*a64);
  a61=(a61+a64);
  a64=(a37*a48);
  a61=(a61-a64);
  a64=(a17*a39);
  a61=(a61-a64);
  a71=(a71+a61);
  a70=(a70+a71);
  a71=(a16*a67);
  a61=(a27*a68);
  a71=(a71-a61);
  a61=(a62*a71);
  a64=2.0299999999999999e-02;
  a69=(a21*a69);
  a72=(a16*a68);
  a69=(a69-a72);
  a72=(a25*a67);
  a69=(a69-a72);
  a72=(a64*a69);
  a61=(a61-a72);
  a70=(a70+a61);
  a58=(a58+a70);
  a70=(a12*a58);
  a52=(a52-a70);
  a01=(a01+a52);
  a52=NNOSC_M(cos)(a03);
  a01=(a01*a52);
  a03=NNOSC_M(sin)(a03);
  a70=(a02*a03);
  a61=(a09*a03);
  a72=(a06*a61);
  a09=(a09*a52);
  a73=(a12*a09);
  a72=(a72+a73);
  a73=(a08*a72);
  a74=(a22*a72);
  a09=(a06*a09);
  a61=(a12*a61);
  a09=(a09-a61);
  a61=(a27*a09);
  a74=(a74+a61);
  a61=(a20*a74);
  a75=(a17*a72);
  a61=(a61-a75);
  a75=(a16*a09);
  a76=(a40*a72);
  a75=(a75-a76);
  a76=(a30*a75);
  a77=(a46*a74);
  a78=(a37*a72);
  a77=(a77+a78);
  a76=(a76-a77);
  a77=(a32*a76);
  a78=(a35*a74);
  a79=(a30*a72);
  a78=(a78+a79);
  a79=(a38*a75);
  a78=(a78+a79);
  a79=(a50*a78);
  a80=(a21*a72);
  a80=(a74-a80);
  a81=(a43*a80);
  a79=(a79+a81);
  a77=(a77-a79);
  a79=(a33*a77);
  a81=(a44*a79);
  a82=(a34*a78);
  a83=(a32*a80);
  a82=(a82+a83);
  a83=(a44*a76);
  a82=(a82+a83);
  a83=(a33*a82);
  a84=(a32*a83);
  a81=(a81-a84);
  a84=(a30*a81);
  a85=(a34*a79);
  a86=(a50*a83);
  a85=(a85+a86);
  a86=(a38*a85);
  a84=(a84+a86);
  a76=(a55*a76);
  a77=(a57*a77);
  a86=(a32*a77);
  a82=(a57*a82);
  a87=(a44*a82);
  a86=(a86+a87);
  a76=(a76+a86);
  a86=(a46*a76);
  a87=(a50*a77);
  a88=(a21*a80);
  a88=(a88-a78);
  a89=(a57*a88);
  a90=(a34*a82);
  a89=(a89-a90);
  a87=(a87+a89);
  a78=(a55*a78);
  a87=(a87-a78);
  a78=(a35*a87);
  a80=(a55*a80);
  a88=(a63*a88);
  a82=(a32*a82);
  a88=(a88+a82);
  a77=(a43*a77);
  a88=(a88-a77);
  a80=(a80+a88);
  a78=(a78-a80);
  a86=(a86+a78);
  a78=(a54*a86);
  a84=(a84+a78);
  a61=(a61-a84);
  a84=(a16*a61);
  a78=(a20*a75);
  a88=(a35*a85);
  a83=(a43*a83);
  a79=(a32*a79);
  a83=(a83+a79);
  a88=(a88+a83);
  a79=(a46*a81);
  a88=(a88-a79);
  a79=(a30*a76);
  a77=(a38*a87);
  a79=(a79-a77);
  a77=(a54*a79);
  a88=(a88+a77);
  a78=(a78+a88);
  a88=(a27*a78);
  a84=(a84-a88);
  a88=(a66*a75);
  a88=(a88+a79);
  a79=(a40*a88);
  a74=(a66*a74);
  a86=(a86-a74);
  a74=(a22*a86);
  a76=(a37*a76);
  a87=(a30*a87);
  a80=(a21*a80);
  a87=(a87+a80);
  a76=(a76+a87);
  a87=(a66*a72);
  a76=(a76-a87);
  a74=(a74+a76);
  a79=(a79+a74);
  a74=(a62*a79);
  a84=(a84-a74);
  a73=(a73+a84);
  a84=(a06*a73);
  a74=(a08*a09);
  a87=(a40*a61);
  a80=(a22*a78);
  a85=(a30*a85);
  a77=(a21*a83);
  a85=(a85-a77);
  a81=(a37*a81);
  a85=(a85-a81);
  a75=(a17*a75);
  a85=(a85-a75);
  a80=(a80+a85);
  a87=(a87+a80);
  a80=(a16*a88);
  a75=(a27*a86);
  a80=(a80-a75);
  a75=(a62*a80);
  a76=(a21*a76);
  a86=(a16*a86);
  a76=(a76-a86);
  a88=(a25*a88);
  a76=(a76-a88);
  a88=(a64*a76);
  a75=(a75-a88);
  a87=(a87+a75);
  a74=(a74+a87);
  a87=(a12*a74);
  a84=(a84-a87);
  a70=(a70+a84);
  a70=(a13*a70);
  a01=(a01+a70);
  a70=(a02*a52);
  a73=(a12*a73);
  a74=(a06*a74);
  a73=(a73+a74);
  a76=(a54*a76);
  a73=(a73-a76);
  a70=(a70+a73);
  a70=(a04*a70);
  a02=(a02*a13);
  a73=2.5773143619289839e-15;
  a02=(a02-a73);
  a73=(a12*a07);
  a76=(a06*a58);
  a73=(a73+a76);
  a76=1.0455636356709874e-14;
  a76=(a76+a69);
  a76=(a54*a76);
  a73=(a73-a76);
  a02=(a02+a73);
  a02=(a02*a03);
  a70=(a70-a02);
  a02=(a21*a85);
  a78=(a16*a78);
  a02=(a02-a78);
  a61=(a25*a61);
  a02=(a02-a61);
  a61=(a64*a79);
  a02=(a02+a61);
  a61=3.3600000000000002e-01;
  a78=(a61*a09);
  a02=(a02-a78);
  a78=4.7999999999999998e+00;
  a09=(a78*a09);
  a09=(a09+a80);
  a09=(a12*a09);
  a72=(a78*a72);
  a79=(a79-a72);
  a79=(a06*a79);
  a09=(a09+a79);
  a09=(a54*a09);
  a09=(a02+a09);
  a79=1.1607192000000000e+01;
  a79=(a79*a03);
  a03=1.0241639999999999e+00;
  a03=(a03*a52);
  a79=(a79+a03);
  a09=(a09-a79);
  a79=(a21*a09);
  a70=(a70+a79);
  a01=(a01+a70);
  if (res[0]!=0) res[0][6]=a01;
  if (res[0]!=0) res[0][7]=a09;
  if (res[0]!=0) res[0][8]=a02;
  if (res[0]!=0) res[0][9]=a85;
  a83=(-a83);
  if (res[0]!=0) res[0][10]=a83;
  if (res[0]!=0) res[0][11]=a00;
  a83=NNOSC_M(sin)(a05);
  a85=(a10*a83);
  a05=NNOSC_M(cos)(a05);
  a02=(a14*a05);
  a85=(a85+a02);
  a02=(a08*a85);
  a09=(a22*a85);
  a10=(a10*a05);
  a14=(a14*a83);
  a10=(a10-a14);
  a14=(a27*a10);
  a09=(a09+a14);
  a14=(a20*a09);
  a01=(a17*a85);
  a14=(a14-a01);
  a01=(a16*a10);
  a70=(a40*a85);
  a01=(a01-a70);
  a70=(a30*a01);
  a79=(a46*a09);
  a03=(a37*a85);
  a79=(a79+a03);
  a70=(a70-a79);
  a79=(a32*a70);
  a03=(a35*a09);
  a52=(a30*a85);
  a03=(a03+a52);
  a52=(a38*a01);
  a03=(a03+a52);
  a52=(a50*a03);
  a72=(a21*a85);
  a72=(a09-a72);
  a80=(a43*a72);
  a52=(a52+a80);
  a79=(a79-a52);
  a52=(a33*a79);
  a80=(a44*a52);
  a73=(a34*a03);
  a76=(a32*a72);
  a73=(a73+a76);
  a76=(a44*a70);
  a73=(a73+a76);
  a76=(a33*a73);
  a69=(a32*a76);
  a80=(a80-a69);
  a69=(a30*a80);
  a74=(a34*a52);
  a84=(a50*a76);
  a74=(a74+a84);
  a84=(a38*a74);
  a69=(a69+a84);
  a70=(a55*a70);
  a79=(a57*a79);
  a84=(a32*a79);
  a73=(a57*a73);
  a87=(a44*a73);
  a84=(a84+a87);
  a70=(a70+a84);
  a84=(a46*a70);
  a87=(a50*a79);
  a75=(a21*a72);
  a75=(a75-a03);
  a88=(a57*a75);
  a86=(a34*a73);
  a88=(a88-a86);
  a87=(a87+a88);
  a03=(a55*a03);
  a87=(a87-a03);
  a03=(a35*a87);
  a72=(a55*a72);
  a75=(a63*a75);
  a73=(a32*a73);
  a75=(a75+a73);
  a79=(a43*a79);
  a75=(a75-a79);
  a72=(a72+a75);
  a03=(a03-a72);
  a84=(a84+a03);
  a03=(a54*a84);
  a69=(a69+a03);
  a14=(a14-a69);
  a69=(a16*a14);
  a03=(a20*a01);
  a75=(a35*a74);
  a76=(a43*a76);
  a52=(a32*a52);
  a76=(a76+a52);
  a75=(a75+a76);
  a52=(a46*a80);
  a75=(a75-a52);
  a52=(a30*a70);
  a79=(a38*a87);
  a52=(a52-a79);
  a79=(a54*a52);
  a75=(a75+a79);
  a03=(a03+a75);
  a75=(a27*a03);
  a69=(a69-a75);
  a75=(a66*a01);
  a75=(a75+a52);
  a52=(a40*a75);
  a09=(a66*a09);
  a84=(a84-a09);
  a09=(a22*a84);
  a70=(a37*a70);
  a87=(a30*a87);
  a72=(a21*a72);
  a87=(a87+a72);
  a70=(a70+a87);
  a87=(a66*a85);
  a70=(a70-a87);
  a09=(a09+a70);
  a52=(a52+a09);
  a09=(a62*a52);
  a69=(a69-a09);
  a02=(a02+a69);
  a69=(a06*a02);
  a09=(a07*a83);
  a69=(a69-a09);
  a09=(a58*a05);
  a08=(a08*a10);
  a87=(a40*a14);
  a72=(a22*a03);
  a74=(a30*a74);
  a79=(a21*a76);
  a74=(a74-a79);
  a80=(a37*a80);
  a74=(a74-a80);
  a01=(a17*a01);
  a74=(a74-a01);
  a72=(a72+a74);
  a87=(a87+a72);
  a72=(a16*a75);
  a01=(a27*a84);
  a72=(a72-a01);
  a01=(a62*a72);
  a70=(a21*a70);
  a84=(a16*a84);
  a70=(a70-a84);
  a75=(a25*a75);
  a70=(a70-a75);
  a75=(a64*a70);
  a01=(a01-a75);
  a87=(a87+a01);
  a08=(a08+a87);
  a87=(a12*a08);
  a09=(a09+a87);
  a69=(a69-a09);
  a69=(a13*a69);
  a07=(a07*a05);
  a02=(a12*a02);
  a07=(a07+a02);
  a08=(a06*a08);
  a58=(a58*a83);
  a08=(a08-a58);
  a07=(a07+a08);
  a70=(a54*a70);
  a07=(a07-a70);
  a07=(a04*a07);
  a70=(a21*a74);
  a03=(a16*a03);
  a70=(a70-a03);
  a14=(a25*a14);
  a70=(a70-a14);
  a14=(a64*a52);
  a70=(a70+a14);
  a61=(a61*a10);
  a70=(a70-a61);
  a61=(a78*a28);
  a61=(a61+a71);
  a61=(a61*a05);
  a10=(a78*a10);
  a10=(a10+a72);
  a10=(a12*a10);
  a61=(a61+a10);
  a85=(a78*a85);
  a52=(a52-a85);
  a52=(a06*a52);
  a78=(a78*a11);
  a78=(a78+a65);
  a78=(a78*a83);
  a52=(a52-a78);
  a61=(a61+a52);
  a61=(a54*a61);
  a61=(a70+a61);
  a52=(a21*a61);
  a07=(a07+a52);
  a69=(a69+a07);
  if (res[0]!=0) res[0][12]=a69;
  if (res[0]!=0) res[0][13]=a61;
  if (res[0]!=0) res[0][14]=a70;
  if (res[0]!=0) res[0][15]=a74;
  a76=(-a76);
  if (res[0]!=0) res[0][16]=a76;
  if (res[0]!=0) res[0][17]=a00;
  a76=NNOSC_M(cos)(a15);
  a74=(a21*a76);
  a70=(a19*a74);
  a15=NNOSC_M(sin)(a15);
  a61=(a24*a15);
  a69=(a21*a15);
  a07=(a11*a69);
  a61=(a61-a07);
  a07=(a26*a76);
  a07=(a76+a07);
  a52=(a28*a07);
  a61=(a61-a52);
  a52=(a20*a61);
  a78=(a35*a61);
  a11=(a11*a74);
  a24=(a24*a76);
  a11=(a11-a24);
  a28=(a28*a15);
  a11=(a11-a28);
  a28=(a38*a11);
  a78=(a78-a28);
  a28=(a34*a78);
  a24=(a32*a61);
  a28=(a28+a24);
  a24=(a30*a11);
  a83=(a46*a61);
  a24=(a24+a83);
  a83=(a44*a24);
  a28=(a28-a83);
  a83=(a33*a28);
  a65=(a32*a83);
  a85=(a32*a24);
  a10=(a50*a78);
  a72=(a43*a61);
  a10=(a10+a72);
  a85=(a85+a10);
  a10=(a33*a85);
  a72=(a44*a10);
  a65=(a65+a72);
  a72=(a30*a65);
  a05=(a34*a10);
  a71=(a50*a83);
  a05=(a05-a71);
  a71=(a38*a05);
  a72=(a72+a71);
  a24=(a55*a24);
  a85=(a57*a85);
  a71=(a32*a85);
  a28=(a57*a28);
  a14=(a44*a28);
  a71=(a71-a14);
  a24=(a24+a71);
  a71=(a46*a24);
  a14=(a55*a78);
  a03=(a50*a85);
  a08=(a34*a28);
  a58=(a21*a61);
  a78=(a78-a58);
  a58=(a57*a78);
  a08=(a08+a58);
  a03=(a03+a08);
  a14=(a14+a03);
  a03=(a35*a14);
  a78=(a63*a78);
  a28=(a32*a28);
  a78=(a78-a28);
  a85=(a43*a85);
  a78=(a78-a85);
  a85=(a55*a61);
  a78=(a78-a85);
  a03=(a03-a78);
  a71=(a71+a03);
  a03=(a54*a71);
  a72=(a72+a03);
  a52=(a52+a72);
  a72=(a40*a52);
  a70=(a70-a72);
  a20=(a20*a11);
  a72=(a35*a05);
  a83=(a43*a83);
  a10=(a32*a10);
  a83=(a83-a10);
  a72=(a72-a83);
  a10=(a46*a65);
  a72=(a72-a10);
  a10=(a30*a24);
  a03=(a38*a14);
  a10=(a10-a03);
  a03=(a54*a10);
  a72=(a72+a03);
  a20=(a20+a72);
  a72=(a22*a20);
  a03=(a60*a69);
  a72=(a72-a03);
  a05=(a30*a05);
  a03=(a21*a83);
  a05=(a05+a03);
  a65=(a37*a65);
  a05=(a05-a65);
  a17=(a17*a11);
  a05=(a05-a17);
  a72=(a72+a05);
  a70=(a70+a72);
  a11=(a66*a11);
  a11=(a11+a10);
  a10=(a16*a11);
  a72=(a67*a15);
  a10=(a10-a72);
  a72=(a68*a07);
  a66=(a66*a61);
  a66=(a66+a71);
  a71=(a27*a66);
  a72=(a72+a71);
  a10=(a10-a72);
  a72=(a62*a10);
  a24=(a37*a24);
  a14=(a30*a14);
  a78=(a21*a78);
  a14=(a14+a78);
  a24=(a24+a14);
  a14=(a21*a24);
  a78=(a16*a66);
  a71=(a68*a15);
  a78=(a78-a71);
  a14=(a14-a78);
  a78=(a67*a76);
  a71=(a25*a11);
  a78=(a78+a71);
  a14=(a14-a78);
  a78=(a64*a14);
  a72=(a72-a78);
  a70=(a70+a72);
  a72=(a06*a70);
  a78=(a19*a15);
  a71=(a16*a52);
  a78=(a78+a71);
  a07=(a60*a07);
  a71=(a27*a20);
  a07=(a07+a71);
  a78=(a78+a07);
  a67=(a67*a74);
  a11=(a40*a11);
  a67=(a67+a11);
  a66=(a22*a66);
  a68=(a68*a69);
  a66=(a66-a68);
  a66=(a66+a24);
  a67=(a67+a66);
  a66=(a62*a67);
  a78=(a78+a66);
  a66=(a12*a78);
  a72=(a72-a66);
  a14=(a54*a14);
  a72=(a72-a14);
  a72=(a04*a72);
  a14=(a21*a05);
  a20=(a16*a20);
  a60=(a60*a15);
  a20=(a20-a60);
  a14=(a14-a20);
  a19=(a19*a76);
  a52=(a25*a52);
  a19=(a19-a52);
  a14=(a14-a19);
  a19=(a64*a67);
  a14=(a14+a19);
  a10=(a12*a10);
  a67=(a06*a67);
  a10=(a10+a67);
  a10=(a54*a10);
  a10=(a14+a10);
  a67=(a21*a10);
  a72=(a72+a67);
  a78=(a06*a78);
  a70=(a12*a70);
  a78=(a78+a70);
  a78=(a13*a78);
  a72=(a72-a78);
  if (res[0]!=0) res[0][18]=a72;
  if (res[0]!=0) res[0][19]=a10;
  if (res[0]!=0) res[0][20]=a14;
  if (res[0]!=0) res[0][21]=a05;
  if (res[0]!=0) res[0][22]=a83;
  if (res[0]!=0) res[0][23]=a00;
  a83=NNOSC_M(cos)(a29);
  a05=(a21*a83);
  a14=(a23*a05);
  a10=(a18*a83);
  a14=(a14+a10);
  a29=NNOSC_M(sin)(a29);
  a10=(a39*a29);
  a14=(a14-a10);
  a10=(a32*a14);
  a72=(a21*a29);
  a23=(a23*a72);
  a18=(a18*a29);
  a23=(a23+a18);
  a18=(a26*a83);
  a18=(a83+a18);
  a39=(a39*a18);
  a23=(a23+a39);
  a39=(a50*a23);
  a10=(a10-a39);
  a39=(a33*a10);
  a78=(a34*a39);
  a70=(a34*a23);
  a67=(a44*a14);
  a70=(a70+a67);
  a67=(a33*a70);
  a19=(a50*a67);
  a78=(a78+a19);
  a19=(a35*a78);
  a52=(a53*a72);
  a19=(a19-a52);
  a52=(a43*a67);
  a76=(a32*a39);
  a52=(a52+a76);
  a19=(a19+a52);
  a76=(a48*a05);
  a39=(a44*a39);
  a67=(a32*a67);
  a39=(a39-a67);
  a67=(a46*a39);
  a76=(a76+a67);
  a19=(a19-a76);
  a14=(a55*a14);
  a10=(a57*a10);
  a76=(a32*a10);
  a70=(a57*a70);
  a67=(a44*a70);
  a76=(a76+a67);
  a14=(a14+a76);
  a76=(a30*a14);
  a67=(a56*a29);
  a76=(a76-a67);
  a67=(a59*a18);
  a20=(a50*a10);
  a60=(a34*a70);
  a15=(a57*a23);
  a60=(a60+a15);
  a20=(a20-a60);
  a55=(a55*a23);
  a20=(a20-a55);
  a55=(a38*a20);
  a67=(a67+a55);
  a76=(a76-a67);
  a67=(a54*a76);
  a19=(a19+a67);
  a67=(a22*a19);
  a55=(a30*a78);
  a60=(a53*a29);
  a55=(a55-a60);
  a60=(a21*a52);
  a55=(a55-a60);
  a60=(a48*a83);
  a15=(a37*a39);
  a60=(a60+a15);
  a55=(a55-a60);
  a67=(a67+a55);
  a39=(a30*a39);
  a48=(a48*a29);
  a39=(a39-a48);
  a53=(a53*a18);
  a78=(a38*a78);
  a53=(a53+a78);
  a39=(a39+a53);
  a05=(a56*a05);
  a53=(a46*a14);
  a05=(a05+a53);
  a53=(a35*a20);
  a72=(a59*a72);
  a53=(a53-a72);
  a70=(a32*a70);
  a63=(a63*a23);
  a70=(a70-a63);
  a10=(a43*a10);
  a70=(a70-a10);
  a53=(a53-a70);
  a05=(a05+a53);
  a53=(a54*a05);
  a39=(a39+a53);
  a53=(a40*a39);
  a67=(a67-a53);
  a53=(a16*a76);
  a10=(a27*a05);
  a53=(a53-a10);
  a10=(a62*a53);
  a56=(a56*a83);
  a14=(a37*a14);
  a56=(a56+a14);
  a20=(a30*a20);
  a59=(a59*a29);
  a20=(a20-a59);
  a70=(a21*a70);
  a20=(a20+a70);
  a56=(a56+a20);
  a20=(a21*a56);
  a70=(a16*a05);
  a20=(a20-a70);
  a70=(a25*a76);
  a20=(a20-a70);
  a70=(a64*a20);
  a10=(a10-a70);
  a67=(a67+a10);
  a10=(a06*a67);
  a70=(a16*a39);
  a59=(a27*a19);
  a70=(a70+a59);
  a76=(a40*a76);
  a05=(a22*a05);
  a05=(a05+a56);
  a76=(a76+a05);
  a05=(a62*a76);
  a70=(a70+a05);
  a05=(a12*a70);
  a10=(a10-a05);
  a20=(a54*a20);
  a10=(a10-a20);
  a10=(a04*a10);
  a20=(a21*a55);
  a19=(a16*a19);
  a20=(a20-a19);
  a39=(a25*a39);
  a20=(a20+a39);
  a39=(a64*a76);
  a20=(a20+a39);
  a53=(a12*a53);
  a76=(a06*a76);
  a53=(a53+a76);
  a53=(a54*a53);
  a53=(a20+a53);
  a76=(a21*a53);
  a10=(a10+a76);
  a70=(a06*a70);
  a67=(a12*a67);
  a70=(a70+a67);
  a70=(a13*a70);
  a10=(a10-a70);
  if (res[0]!=0) res[0][24]=a10;
  if (res[0]!=0) res[0][25]=a53;
  if (res[0]!=0) res[0][26]=a20;
  if (res[0]!=0) res[0][27]=a55;
  a52=(-a52);
  if (res[0]!=0) res[0][28]=a52;
  if (res[0]!=0) res[0][29]=a00;
  a52=NNOSC_M(cos)(a31);
  a55=(a21*a52);
  a20=(a36*a55);
  a53=(a42*a52);
  a20=(a20-a53);
  a31=NNOSC_M(sin)(a31);
  a53=(a45*a31);
  a20=(a20-a53);
  a53=(a33*a20);
  a10=(a34*a53);
  a70=(a21*a31);
  a67=(a51*a70);
  a10=(a10-a67);
  a67=(a47*a55);
  a42=(a42*a31);
  a36=(a36*a70);
  a42=(a42-a36);
  a26=(a26*a52);
  a26=(a52+a26);
  a45=(a45*a26);
  a42=(a42-a45);
  a33=(a33*a42);
  a45=(a50*a33);
  a67=(a67+a45);
  a10=(a10-a67);
  a67=(a35*a10);
  a45=(a47*a52);
  a36=(a43*a33);
  a45=(a45+a36);
  a36=(a32*a53);
  a76=(a51*a31);
  a36=(a36-a76);
  a45=(a45-a36);
  a67=(a67-a45);
  a33=(a32*a33);
  a47=(a47*a31);
  a33=(a33-a47);
  a51=(a51*a26);
  a53=(a44*a53);
  a51=(a51+a53);
  a33=(a33+a51);
  a51=(a46*a33);
  a67=(a67-a51);
  a20=(a57*a20);
  a51=(a32*a20);
  a53=(a49*a31);
  a51=(a51-a53);
  a26=(a41*a26);
  a57=(a57*a42);
  a44=(a44*a57);
  a26=(a26+a44);
  a51=(a51-a26);
  a26=(a30*a51);
  a55=(a49*a55);
  a50=(a50*a20);
  a55=(a55+a50);
  a34=(a34*a57);
  a70=(a41*a70);
  a34=(a34-a70);
  a55=(a55+a34);
  a34=(a38*a55);
  a26=(a26-a34);
  a34=(a54*a26);
  a67=(a67+a34);
  a34=(a22*a67);
  a70=(a30*a10);
  a50=(a21*a45);
  a70=(a70+a50);
  a50=(a37*a33);
  a70=(a70-a50);
  a34=(a34+a70);
  a33=(a30*a33);
  a38=(a38*a10);
  a33=(a33+a38);
  a46=(a46*a51);
  a35=(a35*a55);
  a32=(a32*a57);
  a41=(a41*a31);
  a32=(a32-a41);
  a49=(a49*a52);
  a43=(a43*a20);
  a49=(a49+a43);
  a32=(a32+a49);
  a35=(a35+a32);
  a46=(a46+a35);
  a35=(a54*a46);
  a33=(a33+a35);
  a35=(a40*a33);
  a34=(a34-a35);
  a35=(a16*a26);
  a49=(a27*a46);
  a35=(a35-a49);
  a49=(a62*a35);
  a37=(a37*a51);
  a30=(a30*a55);
  a32=(a21*a32);
  a30=(a30-a32);
  a37=(a37+a30);
  a30=(a21*a37);
  a32=(a16*a46);
  a30=(a30-a32);
  a32=(a25*a26);
  a30=(a30-a32);
  a32=(a64*a30);
  a49=(a49-a32);
  a34=(a34+a49);
  a49=(a06*a34);
  a32=(a16*a33);
  a27=(a27*a67);
  a32=(a32+a27);
  a40=(a40*a26);
  a22=(a22*a46);
  a22=(a22+a37);
  a40=(a40+a22);
  a62=(a62*a40);
  a32=(a32+a62);
  a62=(a12*a32);
  a49=(a49-a62);
  a30=(a54*a30);
  a49=(a49-a30);
  a04=(a04*a49);
  a49=(a21*a70);
  a16=(a16*a67);
  a49=(a49-a16);
  a25=(a25*a33);
  a49=(a49+a25);
  a64=(a64*a40);
  a49=(a49+a64);
  a35=(a12*a35);
  a40=(a06*a40);
  a35=(a35+a40);
  a54=(a54*a35);
  a54=(a49+a54);
  a21=(a21*a54);
  a04=(a04+a21);
  a06=(a06*a32);
  a12=(a12*a34);
  a06=(a06+a12);
  a13=(a13*a06);
  a04=(a04-a13);
  if (res[0]!=0) res[0][30]=a04;
  if (res[0]!=0) res[0][31]=a54;
  if (res[0]!=0) res[0][32]=a49;
  if (res[0]!=0) res[0][33]=a70;
  if (res[0]!=0) res[0][34]=a45;
  if (res[0]!=0) res[0][35]=a00;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_g_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f1(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_g_jac_q_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_g_jac_q_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_g_jac_q_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_g_jac_q_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_g_jac_q_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_g_jac_q_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_g_jac_q_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_g_jac_q_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_g_jac_q_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "dg_dq";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_g_jac_q_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_g_jac_q_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_g_jac_q_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_g_jac_q_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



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
#define casadi_s0 CASADI_PREFIX(s0)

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



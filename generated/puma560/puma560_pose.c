/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_pose_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_pose_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_pose_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_pose_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {3, 1, 1};
static const casadi_int casadi_s2[3] = {3, 3, 1};

/* puma560_pose:(q[6])->(p[3],R[3x3]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27;
  a00=4.3180000000000002e-01;
  a01=arg[0]? arg[0][0] : 0;
  a02=NNOSC_M(cos)(a01);
  a03=arg[0]? arg[0][1] : 0;
  a04=NNOSC_M(cos)(a03);
  a05=(a02*a04);
  a01=NNOSC_M(sin)(a01);
  a06=2.2204460492503131e-16;
  a03=NNOSC_M(sin)(a03);
  a07=(a06*a03);
  a08=(a01*a07);
  a05=(a05-a08);
  a08=(a00*a05);
  a09=2.0299999999999999e-02;
  a10=arg[0]? arg[0][2] : 0;
  a11=NNOSC_M(cos)(a10);
  a12=(a05*a11);
  a13=4.9303806576313238e-32;
  a14=(a13*a03);
  a14=(a03+a14);
  a15=(a02*a14);
  a16=(a06*a04);
  a17=(a01*a16);
  a15=(a15+a17);
  a10=NNOSC_M(sin)(a10);
  a17=(a15*a10);
  a12=(a12-a17);
  a17=(a09*a12);
  a18=1.5004999999999999e-01;
  a19=(a18*a01);
  a17=(a17+a19);
  a08=(a08+a17);
  a17=(a06*a01);
  a05=(a05*a10);
  a15=(a15*a11);
  a05=(a05+a15);
  a17=(a17-a05);
  a15=(a00*a17);
  a08=(a08+a15);
  if (res[0]!=0) res[0][0]=a08;
  a08=(a01*a04);
  a07=(a02*a07);
  a08=(a08+a07);
  a07=(a00*a08);
  a15=(a08*a11);
  a16=(a02*a16);
  a14=(a01*a14);
  a16=(a16-a14);
  a14=(a16*a10);
  a15=(a15+a14);
  a14=(a09*a15);
  a18=(a18*a02);
  a14=(a14-a18);
  a07=(a07+a14);
  a16=(a16*a11);
  a08=(a08*a10);
  a16=(a16-a08);
  a08=(a06*a02);
  a08=(a16-a08);
  a14=(a00*a08);
  a07=(a07+a14);
  if (res[0]!=0) res[0][1]=a07;
  a07=6.7183000000000004e-01;
  a14=(a00*a03);
  a07=(a07+a14);
  a14=(a03*a11);
  a18=(a04*a10);
  a14=(a14+a18);
  a09=(a09*a14);
  a18=3.3317792969000945e-17;
  a09=(a09+a18);
  a07=(a07+a09);
  a04=(a04*a11);
  a03=(a03*a10);
  a04=(a04-a03);
  a03=(a04+a13);
  a00=(a00*a03);
  a07=(a07+a00);
  if (res[0]!=0) res[0][2]=a07;
  a07=arg[0]? arg[0][3] : 0;
  a00=NNOSC_M(cos)(a07);
  a10=(a12*a00);
  a07=NNOSC_M(sin)(a07);
  a11=(a06*a07);
  a09=(a05*a11);
  a18=(a01*a07);
  a09=(a09+a18);
  a10=(a10-a09);
  a09=arg[0]? arg[0][4] : 0;
  a18=NNOSC_M(cos)(a09);
  a19=(a10*a18);
  a09=NNOSC_M(sin)(a09);
  a20=(a17*a09);
  a21=(a13*a07);
  a21=(a07+a21);
  a12=(a12*a21);
  a22=(a06*a00);
  a05=(a05*a22);
  a01=(a01*a00);
  a05=(a05+a01);
  a12=(a12+a05);
  a05=(a06*a09);
  a01=(a12*a05);
  a20=(a20-a01);
  a19=(a19+a20);
  a20=arg[0]? arg[0][5] : 0;
  a01=NNOSC_M(cos)(a20);
  a23=(a19*a01);
  a24=(a17*a18);
  a25=(a06*a18);
  a26=(a12*a25);
  a24=(a24-a26);
  a26=(a13*a09);
  a26=(a09+a26);
  a10=(a10*a26);
  a24=(a24-a10);
  a20=NNOSC_M(sin)(a20);
  a10=(a06*a20);
  a27=(a24*a10);
  a17=(a06*a17);
  a12=(a12+a17);
  a17=(a12*a20);
  a27=(a27-a17);
  a23=(a23+a27);
  if (res[1]!=0) res[1][0]=a23;
  a23=(a15*a00);
  a27=(a16*a11);
  a17=(a02*a07);
  a27=(a27+a17);
  a23=(a23+a27);
  a27=(a23*a18);
  a16=(a16*a22);
  a02=(a02*a00);
  a16=(a16+a02);
  a15=(a15*a21);
  a16=(a16-a15);
  a15=(a16*a05);
  a02=(a08*a09);
  a15=(a15+a02);
  a27=(a27+a15);
  a15=(a27*a01);
  a02=(a16*a25);
  a17=(a08*a18);
  a02=(a02+a17);
  a23=(a23*a26);
  a02=(a02-a23);
  a23=(a02*a10);
  a08=(a06*a08);
  a08=(a08-a16);
  a16=(a08*a20);
  a23=(a23-a16);
  a15=(a15+a23);
  if (res[1]!=0) res[1][1]=a15;
  a15=(a14*a00);
  a11=(a04*a11);
  a07=(a06*a07);
  a11=(a11-a07);
  a15=(a15+a11);
  a11=(a15*a18);
  a04=(a04*a22);
  a00=(a06*a00);
  a04=(a04-a00);
  a14=(a14*a21);
  a04=(a04-a14);
  a05=(a04*a05);
  a09=(a03*a09);
  a05=(a05+a09);
  a11=(a11+a05);
  a05=(a11*a01);
  a25=(a04*a25);
  a18=(a03*a18);
  a25=(a25+a18);
  a15=(a15*a26);
  a25=(a25-a15);
  a10=(a25*a10);
  a03=(a06*a03);
  a03=(a03-a04);
  a04=(a03*a20);
  a10=(a10-a04);
  a05=(a05+a10);
  if (res[1]!=0) res[1][2]=a05;
  a05=(a06*a01);
  a10=(a24*a05);
  a04=(a12*a01);
  a10=(a10-a04);
  a13=(a13*a20);
  a20=(a20+a13);
  a19=(a19*a20);
  a10=(a10-a19);
  if (res[1]!=0) res[1][3]=a10;
  a10=(a02*a05);
  a19=(a08*a01);
  a10=(a10-a19);
  a27=(a27*a20);
  a10=(a10-a27);
  if (res[1]!=0) res[1][4]=a10;
  a05=(a25*a05);
  a01=(a03*a01);
  a05=(a05-a01);
  a11=(a11*a20);
  a05=(a05-a11);
  if (res[1]!=0) res[1][5]=a05;
  a12=(a06*a12);
  a24=(a24+a12);
  if (res[1]!=0) res[1][6]=a24;
  a08=(a06*a08);
  a02=(a02+a08);
  if (res[1]!=0) res[1][7]=a02;
  a06=(a06*a03);
  a25=(a25+a06);
  if (res[1]!=0) res[1][8]=a25;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pose(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_pose_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_pose_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_pose_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_pose_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_pose_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_pose_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real puma560_pose_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pose_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pose_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "p";
    case 1: return "R";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pose_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pose_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_pose_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pose_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



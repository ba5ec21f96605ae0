/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_J_basic_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_J_basic_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_J_basic_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_J_basic_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {6, 6, 1};

/* puma560_J_basic:(q[6])->(J[6x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29;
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
  a21=(-a20);
  if (res[0]!=0) res[0][0]=a21;
  a21=(a01*a04);
  a07=(a02*a07);
  a21=(a21-a07);
  a07=(a00*a21);
  a22=(a21*a11);
  a16=(a01*a16);
  a13=(a02*a13);
  a16=(a16+a13);
  a13=(a16*a10);
  a22=(a22-a13);
  a13=(a09*a22);
  a18=(a18*a02);
  a13=(a13+a18);
  a13=(a07+a13);
  a18=(a06*a02);
  a23=(a21*a10);
  a16=(a16*a11);
  a23=(a23+a16);
  a18=(a18-a23);
  a16=(a00*a18);
  a16=(a13+a16);
  if (res[0]!=0) res[0][1]=a16;
  a24=0.;
  if (res[0]!=0) res[0][2]=a24;
  if (res[0]!=0) res[0][3]=a24;
  if (res[0]!=0) res[0][4]=a24;
  a24=1.;
  if (res[0]!=0) res[0][5]=a24;
  a24=6.7183000000000004e-01;
  a25=(a24*a01);
  a26=(a06*a20);
  a27=(a00*a03);
  a27=(a24+a27);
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
  a10=(a00*a01);
  a26=(a26+a10);
  a25=(a25-a26);
  if (res[0]!=0) res[0][6]=a25;
  a24=(a24*a02);
  a25=(a00*a02);
  a26=(a06*a16);
  a25=(a25-a26);
  a24=(a24-a25);
  if (res[0]!=0) res[0][7]=a24;
  a24=(a16*a01);
  a25=(a20*a02);
  a24=(a24+a25);
  if (res[0]!=0) res[0][8]=a24;
  if (res[0]!=0) res[0][9]=a02;
  a24=(-a01);
  if (res[0]!=0) res[0][10]=a24;
  if (res[0]!=0) res[0][11]=a06;
  a25=9.5878860406628523e-17;
  a05=(a25*a05);
  a26=(a27*a01);
  a05=(a05+a26);
  a26=(a06*a20);
  a10=(a00*a01);
  a26=(a26+a10);
  a05=(a05-a26);
  if (res[0]!=0) res[0][12]=a05;
  a27=(a27*a02);
  a25=(a25*a21);
  a27=(a27-a25);
  a25=(a00*a02);
  a21=(a06*a16);
  a25=(a25-a21);
  a27=(a27-a25);
  if (res[0]!=0) res[0][13]=a27;
  a27=(a16*a01);
  a25=(a20*a02);
  a27=(a27+a25);
  a07=(a07*a01);
  a08=(a08*a02);
  a07=(a07+a08);
  a27=(a27-a07);
  if (res[0]!=0) res[0][14]=a27;
  if (res[0]!=0) res[0][15]=a02;
  if (res[0]!=0) res[0][16]=a24;
  if (res[0]!=0) res[0][17]=a06;
  a24=(a17*a03);
  a27=(a09*a19);
  a24=(a24-a27);
  a27=(a20*a03);
  a07=(a00*a19);
  a27=(a27-a07);
  a24=(a24-a27);
  if (res[0]!=0) res[0][18]=a24;
  a09=(a09*a18);
  a24=(a13*a03);
  a09=(a09-a24);
  a24=(a00*a18);
  a27=(a16*a03);
  a24=(a24-a27);
  a09=(a09-a24);
  if (res[0]!=0) res[0][19]=a09;
  a13=(a13*a19);
  a17=(a17*a18);
  a13=(a13-a17);
  a17=(a16*a19);
  a09=(a20*a18);
  a17=(a17-a09);
  a13=(a13-a17);
  if (res[0]!=0) res[0][20]=a13;
  if (res[0]!=0) res[0][21]=a18;
  if (res[0]!=0) res[0][22]=a19;
  if (res[0]!=0) res[0][23]=a03;
  a13=(a06*a03);
  a17=arg[0]? arg[0][3] : 0;
  a09=NNOSC_M(cos)(a17);
  a24=(a06*a09);
  a27=(a04*a24);
  a07=(a06*a09);
  a27=(a27-a07);
  a17=NNOSC_M(sin)(a17);
  a07=(a15*a17);
  a07=(a17+a07);
  a08=(a28*a07);
  a27=(a27-a08);
  a13=(a13-a27);
  a08=(a20*a13);
  a25=(a06*a19);
  a21=(a14*a24);
  a05=(a01*a09);
  a21=(a21+a05);
  a05=(a12*a07);
  a21=(a21-a05);
  a25=(a25-a21);
  a05=(a00*a25);
  a08=(a08-a05);
  a05=(a20*a13);
  a26=(a00*a25);
  a05=(a05-a26);
  a08=(a08-a05);
  if (res[0]!=0) res[0][24]=a08;
  a07=(a22*a07);
  a24=(a23*a24);
  a08=(a02*a09);
  a24=(a24+a08);
  a07=(a07+a24);
  a24=(a06*a18);
  a24=(a07+a24);
  a08=(a00*a24);
  a05=(a16*a13);
  a08=(a08-a05);
  a05=(a00*a24);
  a26=(a16*a13);
  a05=(a05-a26);
  a08=(a08-a05);
  if (res[0]!=0) res[0][25]=a08;
  a08=(a16*a25);
  a05=(a20*a24);
  a08=(a08-a05);
  a05=(a16*a25);
  a26=(a20*a24);
  a05=(a05-a26);
  a08=(a08-a05);
  if (res[0]!=0) res[0][26]=a08;
  if (res[0]!=0) res[0][27]=a24;
  if (res[0]!=0) res[0][28]=a25;
  if (res[0]!=0) res[0][29]=a13;
  a08=arg[0]? arg[0][4] : 0;
  a05=NNOSC_M(cos)(a08);
  a26=(a06*a05);
  a27=(a27*a26);
  a03=(a03*a05);
  a27=(a27+a03);
  a28=(a28*a09);
  a03=(a06*a17);
  a04=(a04*a03);
  a10=(a06*a17);
  a04=(a04-a10);
  a28=(a28+a04);
  a08=NNOSC_M(sin)(a08);
  a15=(a15*a08);
  a08=(a08+a15);
  a28=(a28*a08);
  a27=(a27-a28);
  a13=(a06*a13);
  a27=(a27+a13);
  a13=(a20*a27);
  a21=(a21*a26);
  a19=(a19*a05);
  a21=(a21+a19);
  a12=(a12*a09);
  a14=(a14*a03);
  a01=(a01*a17);
  a14=(a14+a01);
  a12=(a12+a14);
  a12=(a12*a08);
  a21=(a21-a12);
  a25=(a06*a25);
  a21=(a21+a25);
  a25=(a00*a21);
  a13=(a13-a25);
  a25=(a20*a27);
  a12=(a00*a21);
  a25=(a25-a12);
  a13=(a13-a25);
  if (res[0]!=0) res[0][30]=a13;
  a18=(a18*a05);
  a07=(a07*a26);
  a18=(a18-a07);
  a22=(a22*a09);
  a23=(a23*a03);
  a02=(a02*a17);
  a23=(a23+a02);
  a22=(a22-a23);
  a22=(a22*a08);
  a18=(a18-a22);
  a06=(a06*a24);
  a18=(a18+a06);
  a06=(a00*a18);
  a24=(a16*a27);
  a06=(a06-a24);
  a00=(a00*a18);
  a24=(a16*a27);
  a00=(a00-a24);
  a06=(a06-a00);
  if (res[0]!=0) res[0][31]=a06;
  a06=(a16*a21);
  a00=(a20*a18);
  a06=(a06-a00);
  a16=(a16*a21);
  a20=(a20*a18);
  a16=(a16-a20);
  a06=(a06-a16);
  if (res[0]!=0) res[0][32]=a06;
  if (res[0]!=0) res[0][33]=a18;
  if (res[0]!=0) res[0][34]=a21;
  if (res[0]!=0) res[0][35]=a27;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_J_basic(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_J_basic_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_J_basic_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_J_basic_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_J_basic_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_J_basic_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_J_basic_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_J_basic_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_J_basic_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_J_basic_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "J";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_J_basic_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_J_basic_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_J_basic_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_J_basic_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



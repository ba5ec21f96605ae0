/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_nn_observer_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_nn_observer_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_nn_observer_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_nn_observer_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {18, 1, 1};
static const casadi_int casadi_s2[3] = {30, 1, 1};

/* puma560_nn_observer:(q_m[6],obs[18],ref[18],gain[30])->(obs_dot[18]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44, a45, a46, a47;
  casadi_real a48, a49, a50, a51, a52;
  a00=arg[1]? arg[1][6] : 0;
  a01=arg[3]? arg[3][18] : 0;
  a02=arg[3]? arg[3][12] : 0;
  a03=(a01+a02);
  a04=4.3180000000000002e-01;
  a05=arg[0]? arg[0][0] : 0;
  a06=NNOSC_M(cos)(a05);
  a07=arg[0]? arg[0][1] : 0;
  a08=NNOSC_M(cos)(a07);
  a09=(a06*a08);
  a05=NNOSC_M(sin)(a05);
  a10=2.2204460492503131e-16;
  a07=NNOSC_M(sin)(a07);
  a11=(a10*a07);
  a12=(a05*a11);
  a09=(a09-a12);
  a12=(a04*a09);
  a13=2.0299999999999999e-02;
  a14=arg[0]? arg[0][2] : 0;
  a15=NNOSC_M(cos)(a14);
  a16=(a09*a15);
  a17=4.9303806576313238e-32;
  a18=(a17*a07);
  a18=(a07+a18);
  a19=(a06*a18);
  a20=(a10*a08);
  a21=(a05*a20);
  a19=(a19+a21);
  a14=NNOSC_M(sin)(a14);
  a21=(a19*a14);
  a16=(a16-a21);
  a21=(a13*a16);
  a22=1.5004999999999999e-01;
  a23=(a22*a05);
  a21=(a21+a23);
  a12=(a12+a21);
  a21=(a10*a05);
  a09=(a09*a14);
  a19=(a19*a15);
  a09=(a09+a19);
  a21=(a21-a09);
  a19=(a04*a21);
  a12=(a12+a19);
  a19=arg[1]? arg[1][0] : 0;
  a19=(a12-a19);
  a03=(a03*a19);
  a00=(a00+a03);
  if (res[0]!=0) res[0][0]=a00;
  a03=arg[1]? arg[1][7] : 0;
  a23=arg[3]? arg[3][19] : 0;
  a24=arg[3]? arg[3][13] : 0;
  a25=(a23+a24);
  a26=(a05*a08);
  a11=(a06*a11);
  a26=(a26+a11);
  a11=(a04*a26);
  a27=(a26*a15);
  a20=(a06*a20);
  a18=(a05*a18);
  a20=(a20-a18);
  a18=(a20*a14);
  a27=(a27+a18);
  a18=(a13*a27);
  a22=(a22*a06);
  a18=(a18-a22);
  a11=(a11+a18);
  a20=(a20*a15);
  a26=(a26*a14);
  a20=(a20-a26);
  a26=(a10*a06);
  a26=(a20-a26);
  a18=(a04*a26);
  a11=(a11+a18);
  a18=arg[1]? arg[1][1] : 0;
  a18=(a11-a18);
  a25=(a25*a18);
  a03=(a03+a25);
  if (res[0]!=0) res[0][1]=a03;
  a25=arg[1]? arg[1][8] : 0;
  a22=arg[3]? arg[3][20] : 0;
  a28=arg[3]? arg[3][14] : 0;
  a29=(a22+a28);
  a30=6.7183000000000004e-01;
  a31=(a04*a07);
  a30=(a30+a31);
  a31=(a07*a15);
  a32=(a08*a14);
  a31=(a31+a32);
  a13=(a13*a31);
  a32=3.3317792969000945e-17;
  a13=(a13+a32);
  a30=(a30+a13);
  a08=(a08*a15);
  a07=(a07*a14);
  a08=(a08-a07);
  a07=(a08+a17);
  a04=(a04*a07);
  a30=(a30+a04);
  a04=arg[1]? arg[1][2] : 0;
  a04=(a30-a04);
  a29=(a29*a04);
  a25=(a25+a29);
  if (res[0]!=0) res[0][2]=a25;
  a29=arg[1]? arg[1][9] : 0;
  a14=arg[3]? arg[3][21] : 0;
  a15=arg[3]? arg[3][15] : 0;
  a13=(a14+a15);
  a32=arg[0]? arg[0][4] : 0;
  a33=NNOSC_M(cos)(a32);
  a34=(a21*a33);
  a35=arg[0]? arg[0][3] : 0;
  a36=NNOSC_M(sin)(a35);
  a37=(a17*a36);
  a37=(a36+a37);
  a38=(a16*a37);
  a35=NNOSC_M(cos)(a35);
  a39=(a10*a35);
  a40=(a09*a39);
  a41=(a05*a35);
  a40=(a40+a41);
  a38=(a38+a40);
  a40=(a10*a33);
  a41=(a38*a40);
  a34=(a34-a41);
  a16=(a16*a35);
  a41=(a10*a36);
  a09=(a09*a41);
  a05=(a05*a36);
  a09=(a09+a05);
  a16=(a16-a09);
  a32=NNOSC_M(sin)(a32);
  a09=(a17*a32);
  a09=(a32+a09);
  a05=(a16*a09);
  a34=(a34-a05);
  a05=arg[0]? arg[0][5] : 0;
  a42=NNOSC_M(cos)(a05);
  a43=(a10*a42);
  a43=(a34*a43);
  a44=(a10*a21);
  a44=(a38+a44);
  a45=(a44*a42);
  a43=(a43-a45);
  a16=(a16*a33);
  a21=(a21*a32);
  a45=(a10*a32);
  a38=(a38*a45);
  a21=(a21-a38);
  a16=(a16+a21);
  a05=NNOSC_M(sin)(a05);
  a17=(a17*a05);
  a17=(a05+a17);
  a17=(a16*a17);
  a43=(a43-a17);
  a17=(a10*a44);
  a17=(a34+a17);
  a21=NNOSC_M(atan2)(a43,a17);
  a38=arg[1]? arg[1][3] : 0;
  a38=(a21-a38);
  a13=(a13*a38);
  a29=(a29+a13);
  if (res[0]!=0) res[0][3]=a29;
  a13=arg[1]? arg[1][10] : 0;
  a46=arg[3]? arg[3][22] : 0;
  a47=arg[3]? arg[3][16] : 0;
  a48=(a46+a47);
  a16=(a16*a42);
  a49=(a10*a05);
  a34=(a34*a49);
  a44=(a44*a05);
  a34=(a34-a44);
  a16=(a16+a34);
  a16=(-a16);
  a43=casadi_sq(a43);
  a17=casadi_sq(a17);
  a43=(a43+a17);
  a43=NNOSC_M(sqrt)(a43);
  a16=NNOSC_M(atan2)(a16,a43);
  a43=arg[1]? arg[1][4] : 0;
  a43=(a16-a43);
  a48=(a48*a43);
  a13=(a13+a48);
  if (res[0]!=0) res[0][4]=a13;
  a48=arg[1]? arg[1][11] : 0;
  a17=arg[3]? arg[3][23] : 0;
  a34=arg[3]? arg[3][17] : 0;
  a44=(a17+a34);
  a50=(a27*a35);
  a51=(a20*a41);
  a52=(a06*a36);
  a51=(a51+a52);
  a50=(a50+a51);
  a51=(a50*a33);
  a20=(a20*a39);
  a06=(a06*a35);
  a20=(a20+a06);
  a27=(a27*a37);
  a20=(a20-a27);
  a27=(a20*a45);
  a06=(a26*a32);
  a27=(a27+a06);
  a51=(a51+a27);
  a51=(a51*a42);
  a27=(a20*a40);
  a06=(a26*a33);
  a27=(a27+a06);
  a50=(a50*a09);
  a27=(a27-a50);
  a27=(a27*a49);
  a26=(a10*a26);
  a26=(a26-a20);
  a26=(a26*a05);
  a27=(a27-a26);
  a51=(a51+a27);
  a27=(a31*a35);
  a41=(a08*a41);
  a36=(a10*a36);
  a41=(a41-a36);
  a27=(a27+a41);
  a41=(a27*a33);
  a08=(a08*a39);
  a35=(a10*a35);
  a08=(a08-a35);
  a31=(a31*a37);
  a08=(a08-a31);
  a45=(a08*a45);
  a32=(a07*a32);
  a45=(a45+a32);
  a41=(a41+a45);
  a41=(a41*a42);
  a40=(a08*a40);
  a33=(a07*a33);
  a40=(a40+a33);
  a27=(a27*a09);
  a40=(a40-a27);
  a40=(a40*a49);
  a10=(a10*a07);
  a10=(a10-a08);
  a10=(a10*a05);
  a40=(a40-a10);
  a41=(a41+a40);
  a41=(-a41);
  a51=NNOSC_M(atan2)(a51,a41);
  a41=arg[1]? arg[1][5] : 0;
  a41=(a51-a41);
  a44=(a44*a41);
  a48=(a48+a44);
  if (res[0]!=0) res[0][5]=a48;
  a44=arg[2]? arg[2][12] : 0;
  a40=arg[3]? arg[3][0] : 0;
  a10=arg[2]? arg[2][6] : 0;
  a10=(a10-a00);
  a40=(a40*a10);
  a44=(a44+a40);
  a40=arg[3]? arg[3][6] : 0;
  a10=arg[2]? arg[2][0] : 0;
  a10=(a10-a12);
  a40=(a40*a10);
  a44=(a44+a40);
  a01=(a01*a02);
  a01=(a01*a19);
  a44=(a44+a01);
  if (res[0]!=0) res[0][6]=a44;
  a44=arg[2]? arg[2][13] : 0;
  a01=arg[3]? arg[3][1] : 0;
  a19=arg[2]? arg[2][7] : 0;
  a19=(a19-a03);
  a01=(a01*a19);
  a44=(a44+a01);
  a01=arg[3]? arg[3][7] : 0;
  a19=arg[2]? arg[2][1] : 0;
  a19=(a19-a11);
  a01=(a01*a19);
  a44=(a44+a01);
  a23=(a23*a24);
  a23=(a23*a18);
  a44=(a44+a23);
  if (res[0]!=0) res[0][7]=a44;
  a44=arg[2]? arg[2][14] : 0;
  a23=arg[3]? arg[3][2] : 0;
  a18=arg[2]? arg[2][8] : 0;
  a18=(a18-a25);
  a23=(a23*a18);
  a44=(a44+a23);
  a23=arg[3]? arg[3][8] : 0;
  a18=arg[2]? arg[2][2] : 0;
  a18=(a18-a30);
  a23=(a23*a18);
  a44=(a44+a23);
  a22=(a22*a28);
  a22=(a22*a04);
  a44=(a44+a22);
  if (res[0]!=0) res[0][8]=a44;
  a44=arg[2]? arg[2][15] : 0;
  a22=arg[3]? arg[3][3] : 0;
  a04=arg[2]? arg[2][9] : 0;
  a04=(a04-a29);
  a22=(a22*a04);
  a44=(a44+a22);
  a22=arg[3]? arg[3][9] : 0;
  a04=arg[2]? arg[2][3] : 0;
  a04=(a04-a21);
  a22=(a22*a04);
  a44=(a44+a22);
  a14=(a14*a15);
  a14=(a14*a38);
  a44=(a44+a14);
  if (res[0]!=0) res[0][9]=a44;
  a44=arg[2]? arg[2][16] : 0;
  a14=arg[3]? arg[3][4] : 0;
  a38=arg[2]? arg[2][10] : 0;
  a38=(a38-a13);
  a14=(a14*a38);
  a44=(a44+a14);
  a14=arg[3]? arg[3][10] : 0;
  a38=arg[2]? arg[2][4] : 0;
  a38=(a38-a16);
  a14=(a14*a38);
  a44=(a44+a14);
  a46=(a46*a47);
  a46=(a46*a43);
  a44=(a44+a46);
  if (res[0]!=0) res[0][10]=a44;
  a44=arg[2]? arg[2][17] : 0;
  a46=arg[3]? arg[3][5] : 0;
  a43=arg[2]? arg[2][11] : 0;
  a43=(a43-a48);
  a46=(a46*a43);
  a44=(a44+a46);
  a46=arg[3]? arg[3][11] : 0;
  a43=arg[2]? arg[2][5] : 0;
  a43=(a43-a51);
  a46=(a46*a43);
  a44=(a44+a46);
  a17=(a17*a34);
  a17=(a17*a41);
  a44=(a44+a17);
  if (res[0]!=0) res[0][11]=a44;
  if (res[0]!=0) res[0][12]=a10;
  if (res[0]!=0) res[0][13]=a19;
  if (res[0]!=0) res[0][14]=a18;
  if (res[0]!=0) res[0][15]=a04;
  if (res[0]!=0) res[0][16]=a38;
  if (res[0]!=0) res[0][17]=a43;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_nn_observer_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int puma560_nn_observer_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_nn_observer_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_nn_observer_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q_m";
    case 1: return "obs";
    case 2: return "ref";
    case 3: return "gain";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_nn_observer_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "obs_dot";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_nn_observer_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_nn_observer_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



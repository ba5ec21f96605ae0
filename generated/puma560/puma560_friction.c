/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_friction_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_friction_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_friction_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_friction_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};

/* puma560_friction:(qd[6])->(tau_f[6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5;
  a0=5.8018217679507993e+00;
  a1=arg[0]? arg[0][0] : 0;
  a0=(a0*a1);
  a2=2.5983606500000004e+01;
  a3=1.2991803250000002e+01;
  a4=-3.9999999999999994e+02;
  a5=casadi_sq(a1);
  a5=(a4*a5);
  a5=NNOSC_M(exp)(a5);
  a3=(a3*a5);
  a2=(a2+a3);
  a1=casadi_sign(a1);
  a2=(a2*a1);
  a0=(a0+a2);
  if (res[0]!=0) res[0][0]=a0;
  a0=9.4968686418249995e+00;
  a2=arg[0]? arg[0][1] : 0;
  a0=(a0*a2);
  a1=1.0619777500000000e+01;
  a3=5.3098887499999998e+00;
  a5=casadi_sq(a2);
  a5=(a4*a5);
  a5=NNOSC_M(exp)(a5);
  a3=(a3*a5);
  a1=(a1+a3);
  a2=casadi_sign(a2);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][1]=a0;
  a0=3.9804259903721997e+00;
  a1=arg[0]? arg[0][2] : 0;
  a0=(a0*a1);
  a2=6.3641965500000000e+00;
  a3=3.1820982750000000e+00;
  a5=casadi_sq(a1);
  a5=(a4*a5);
  a5=NNOSC_M(exp)(a5);
  a3=(a3*a5);
  a2=(a2+a3);
  a1=casadi_sign(a1);
  a2=(a2*a1);
  a0=(a0+a2);
  if (res[0]!=0) res[0][2]=a0;
  a0=4.1164522969715200e-01;
  a2=arg[0]? arg[0][3] : 0;
  a0=(a0*a2);
  a1=1.0683114199999999e+00;
  a3=5.3415570999999995e-01;
  a5=casadi_sq(a2);
  a5=(a4*a5);
  a5=NNOSC_M(exp)(a5);
  a3=(a3*a5);
  a1=(a1+a3);
  a2=casadi_sign(a2);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][3]=a0;
  a0=4.2728302093539999e-01;
  a1=arg[0]? arg[0][4] : 0;
  a0=(a0*a1);
  a2=8.5444523999999999e-01;
  a3=4.2722262000000000e-01;
  a5=casadi_sq(a1);
  a5=(a4*a5);
  a5=NNOSC_M(exp)(a5);
  a3=(a3*a5);
  a2=(a2+a3);
  a1=casadi_sign(a1);
  a2=(a2*a1);
  a0=(a0+a2);
  if (res[0]!=0) res[0][4]=a0;
  a0=2.1582325327320001e-01;
  a2=arg[0]? arg[0][5] : 0;
  a0=(a0*a2);
  a1=5.5443978000000005e-01;
  a3=2.7721989000000002e-01;
  a5=casadi_sq(a2);
  a4=(a4*a5);
  a4=NNOSC_M(exp)(a4);
  a3=(a3*a4);
  a1=(a1+a3);
  a2=casadi_sign(a2);
  a1=(a1*a2);
  a0=(a0+a1);
  if (res[0]!=0) res[0][5]=a0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_friction(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_friction_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_friction_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_friction_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_friction_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_friction_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_friction_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_friction_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_friction_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "qd";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_friction_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "tau_f";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_friction_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_friction_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_friction_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_friction_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



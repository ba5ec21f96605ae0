/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_pose_jac_q_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_pose_jac_q_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_pose_jac_q_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_pose_jac_q_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {3, 6, 1};
static const casadi_int casadi_s2[3] = {9, 6, 1};

/* puma560_pose_jac_q:(q[6])->(dp_dq[3x6],dR_dq[9x6]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a00, a01, a02, a03, a04, a05, a06, a07, a08, a09, a10, a11;
  casadi_real a12, a13, a14, a15, a16, a17, a18, a19, a20, a21, a22, a23;
  casadi_real a24, a25, a26, a27, a28, a29, a30, a31, a32, a33, a34, a35;
  casadi_real a36, a37, a38, a39, a40, a41, a42, a43, a44;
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
  a14=(a04*a14);
  a03=(a03-a14);
  a14=4.3180000000000002e-01;
  a20=(a14*a10);
  a03=(a03-a20);
  a20=(a11*a02);
  a17=(a06*a17);
  a10=(a15*a10);
  a17=(a17-a10);
  a20=(a20-a17);
  a20=(a14*a20);
  a03=(a03+a20);
  if (res[0]!=0) res[0][0]=a03;
  a03=(a08*a02);
  a20=(a13*a09);
  a03=(a03-a20);
  a20=(a14*a03);
  a17=(a06*a03);
  a10=(a16*a09);
  a02=(a19*a02);
  a10=(a10+a02);
  a02=(a15*a10);
  a17=(a17-a02);
  a17=(a04*a17);
  a00=(a00*a09);
  a17=(a17+a00);
  a20=(a20+a17);
  a09=(a11*a09);
  a10=(a06*a10);
  a03=(a15*a03);
  a10=(a10+a03);
  a09=(a09-a10);
  a09=(a14*a09);
  a20=(a20+a09);
  if (res[0]!=0) res[0][1]=a20;
  a20=0.;
  if (res[0]!=0) res[0][2]=a20;
  a09=NNOSC_M(cos)(a01);
  a10=NNOSC_M(sin)(a07);
  a03=(a09*a10);
  a17=NNOSC_M(sin)(a01);
  a00=NNOSC_M(cos)(a07);
  a02=(a11*a00);
  a21=(a17*a02);
  a03=(a03+a21);
  a21=(a14*a03);
  a22=(a06*a03);
  a23=(a18*a00);
  a23=(a00+a23);
  a24=(a09*a23);
  a25=(a11*a10);
  a26=(a17*a25);
  a24=(a24-a26);
  a26=(a15*a24);
  a22=(a22+a26);
  a22=(a04*a22);
  a21=(a21+a22);
  a24=(a06*a24);
  a03=(a15*a03);
  a24=(a24-a03);
  a24=(a14*a24);
  a21=(a21+a24);
  a21=(-a21);
  if (res[0]!=0) res[0][3]=a21;
  a02=(a09*a02);
  a21=(a17*a10);
  a02=(a02-a21);
  a21=(a14*a02);
  a24=(a06*a02);
  a25=(a09*a25);
  a23=(a17*a23);
  a25=(a25+a23);
  a23=(a15*a25);
  a24=(a24-a23);
  a24=(a04*a24);
  a21=(a21+a24);
  a25=(a06*a25);
  a02=(a15*a02);
  a25=(a25+a02);
  a25=(a14*a25);
  a21=(a21-a25);
  if (res[0]!=0) res[0][4]=a21;
  a21=(a14*a00);
  a25=(a06*a00);
  a02=(a15*a10);
  a25=(a25-a02);
  a25=(a04*a25);
  a21=(a21+a25);
  a10=(a06*a10);
  a00=(a15*a00);
  a10=(a10+a00);
  a10=(a14*a10);
  a21=(a21-a10);
  if (res[0]!=0) res[0][5]=a21;
  a21=(a09*a08);
  a10=(a17*a13);
  a21=(a21-a10);
  a10=NNOSC_M(sin)(a05);
  a00=(a21*a10);
  a25=(a09*a19);
  a02=(a17*a16);
  a25=(a25+a02);
  a02=NNOSC_M(cos)(a05);
  a24=(a25*a02);
  a00=(a00+a24);
  a00=(a04*a00);
  a24=(a21*a02);
  a23=(a25*a10);
  a24=(a24-a23);
  a24=(a14*a24);
  a00=(a00+a24);
  a00=(-a00);
  if (res[0]!=0) res[0][6]=a00;
  a00=(a09*a16);
  a24=(a17*a19);
  a00=(a00-a24);
  a24=(a00*a02);
  a23=(a17*a08);
  a03=(a09*a13);
  a23=(a23+a03);
  a03=(a23*a10);
  a24=(a24-a03);
  a24=(a04*a24);
  a03=(a00*a10);
  a22=(a23*a02);
  a03=(a03+a22);
  a03=(a14*a03);
  a24=(a24-a03);
  if (res[0]!=0) res[0][7]=a24;
  a24=(a08*a02);
  a03=(a12*a10);
  a24=(a24-a03);
  a04=(a04*a24);
  a10=(a08*a10);
  a02=(a12*a02);
  a10=(a10+a02);
  a14=(a14*a10);
  a04=(a04-a14);
  if (res[0]!=0) res[0][8]=a04;
  if (res[0]!=0) res[0][9]=a20;
  if (res[0]!=0) res[0][10]=a20;
  if (res[0]!=0) res[0][11]=a20;
  if (res[0]!=0) res[0][12]=a20;
  if (res[0]!=0) res[0][13]=a20;
  if (res[0]!=0) res[0][14]=a20;
  if (res[0]!=0) res[0][15]=a20;
  if (res[0]!=0) res[0][16]=a20;
  if (res[0]!=0) res[0][17]=a20;
  a04=arg[0]? arg[0][5] : 0;
  a14=NNOSC_M(cos)(a04);
  a10=arg[0]? arg[0][4] : 0;
  a02=NNOSC_M(sin)(a10);
  a24=NNOSC_M(cos)(a01);
  a03=(a11*a24);
  a22=(a16*a24);
  a01=NNOSC_M(sin)(a01);
  a26=(a19*a01);
  a22=(a22-a26);
  a26=(a06*a22);
  a27=(a08*a01);
  a28=(a13*a24);
  a27=(a27+a28);
  a28=(a15*a27);
  a26=(a26-a28);
  a03=(a03-a26);
  a28=(a02*a03);
  a29=(a11*a02);
  a30=arg[0]? arg[0][3] : 0;
  a31=NNOSC_M(cos)(a30);
  a32=(a11*a31);
  a33=(a32*a26);
  a34=(a31*a24);
  a33=(a33+a34);
  a34=NNOSC_M(sin)(a30);
  a35=(a18*a34);
  a35=(a34+a35);
  a27=(a06*a27);
  a22=(a15*a22);
  a27=(a27+a22);
  a22=(a35*a27);
  a33=(a33-a22);
  a22=(a29*a33);
  a28=(a28-a22);
  a22=NNOSC_M(cos)(a10);
  a27=(a31*a27);
  a36=(a11*a34);
  a26=(a36*a26);
  a37=(a34*a24);
  a26=(a26+a37);
  a27=(a27+a26);
  a26=(a22*a27);
  a28=(a28-a26);
  a26=(a14*a28);
  a37=NNOSC_M(sin)(a04);
  a38=(a11*a37);
  a39=(a22*a03);
  a40=(a11*a22);
  a41=(a40*a33);
  a39=(a39-a41);
  a41=(a18*a02);
  a41=(a02+a41);
  a27=(a41*a27);
  a39=(a39+a27);
  a27=(a38*a39);
  a03=(a11*a03);
  a33=(a33+a03);
  a03=(a37*a33);
  a27=(a27-a03);
  a26=(a26+a27);
  if (res[1]!=0) res[1][0]=a26;
  a26=(a08*a24);
  a13=(a13*a01);
  a26=(a26-a13);
  a13=(a06*a26);
  a16=(a16*a01);
  a19=(a19*a24);
  a16=(a16+a19);
  a19=(a15*a16);
  a13=(a13-a19);
  a19=(a31*a13);
  a16=(a06*a16);
  a26=(a15*a26);
  a16=(a16+a26);
  a26=(a36*a16);
  a24=(a34*a01);
  a26=(a26+a24);
  a19=(a19-a26);
  a26=(a22*a19);
  a24=(a11*a01);
  a24=(a24-a16);
  a27=(a02*a24);
  a16=(a32*a16);
  a01=(a31*a01);
  a16=(a16+a01);
  a13=(a35*a13);
  a16=(a16+a13);
  a13=(a29*a16);
  a27=(a27-a13);
  a26=(a26+a27);
  a27=(a14*a26);
  a13=(a22*a24);
  a01=(a40*a16);
  a13=(a13-a01);
  a19=(a41*a19);
  a13=(a13-a19);
  a19=(a38*a13);
  a24=(a11*a24);
  a24=(a24+a16);
  a16=(a37*a24);
  a19=(a19-a16);
  a27=(a27+a19);
  if (res[1]!=0) res[1][1]=a27;
  if (res[1]!=0) res[1][2]=a20;
  a27=(a11*a14);
  a19=(a27*a39);
  a16=(a14*a33);
  a19=(a19-a16);
  a16=(a18*a37);
  a16=(a37+a16);
  a28=(a16*a28);
  a19=(a19-a28);
  if (res[1]!=0) res[1][3]=a19;
  a19=(a27*a13);
  a28=(a14*a24);
  a19=(a19-a28);
  a26=(a16*a26);
  a19=(a19-a26);
  if (res[1]!=0) res[1][4]=a19;
  if (res[1]!=0) res[1][5]=a20;
  a33=(a11*a33);
  a39=(a39+a33);
  if (res[1]!=0) res[1][6]=a39;
  a24=(a11*a24);
  a13=(a13+a24);
  if (res[1]!=0) res[1][7]=a13;
  if (res[1]!=0) res[1][8]=a20;
  a13=NNOSC_M(sin)(a07);
  a24=(a09*a13);
  a07=NNOSC_M(cos)(a07);
  a39=(a11*a07);
  a33=(a17*a39);
  a24=(a24+a33);
  a33=(a06*a24);
  a19=(a18*a07);
  a19=(a07+a19);
  a26=(a09*a19);
  a28=(a11*a13);
  a01=(a17*a28);
  a26=(a26-a01);
  a01=(a15*a26);
  a33=(a33+a01);
  a01=(a31*a33);
  a26=(a06*a26);
  a24=(a15*a24);
  a26=(a26-a24);
  a24=(a36*a26);
  a01=(a01+a24);
  a24=(a41*a01);
  a03=(a22*a26);
  a42=(a32*a26);
  a33=(a35*a33);
  a42=(a42-a33);
  a33=(a40*a42);
  a03=(a03+a33);
  a24=(a24-a03);
  a03=(a38*a24);
  a33=(a11*a26);
  a33=(a42-a33);
  a43=(a37*a33);
  a03=(a03-a43);
  a01=(a22*a01);
  a26=(a02*a26);
  a42=(a29*a42);
  a26=(a26+a42);
  a01=(a01+a26);
  a26=(a14*a01);
  a03=(a03-a26);
  if (res[1]!=0) res[1][9]=a03;
  a39=(a09*a39);
  a03=(a17*a13);
  a39=(a39-a03);
  a03=(a06*a39);
  a28=(a09*a28);
  a19=(a17*a19);
  a28=(a28+a19);
  a19=(a15*a28);
  a03=(a03-a19);
  a19=(a31*a03);
  a28=(a06*a28);
  a39=(a15*a39);
  a28=(a28+a39);
  a39=(a36*a28);
  a19=(a19-a39);
  a39=(a22*a19);
  a26=(a32*a28);
  a03=(a35*a03);
  a26=(a26+a03);
  a03=(a29*a26);
  a42=(a02*a28);
  a03=(a03+a42);
  a39=(a39-a03);
  a03=(a14*a39);
  a42=(a40*a26);
  a43=(a22*a28);
  a42=(a42+a43);
  a19=(a41*a19);
  a42=(a42+a19);
  a19=(a38*a42);
  a28=(a11*a28);
  a26=(a26-a28);
  a28=(a37*a26);
  a19=(a19+a28);
  a03=(a03-a19);
  if (res[1]!=0) res[1][10]=a03;
  a03=(a06*a07);
  a19=(a15*a13);
  a03=(a03-a19);
  a19=(a31*a03);
  a13=(a06*a13);
  a07=(a15*a07);
  a13=(a13+a07);
  a07=(a36*a13);
  a19=(a19-a07);
  a07=(a22*a19);
  a28=(a32*a13);
  a03=(a35*a03);
  a28=(a28+a03);
  a03=(a29*a28);
  a43=(a02*a13);
  a03=(a03+a43);
  a07=(a07-a03);
  a03=(a14*a07);
  a43=(a40*a28);
  a44=(a22*a13);
  a43=(a43+a44);
  a19=(a41*a19);
  a43=(a43+a19);
  a19=(a38*a43);
  a13=(a11*a13);
  a28=(a28-a13);
  a13=(a37*a28);
  a19=(a19+a13);
  a03=(a03-a19);
  if (res[1]!=0) res[1][11]=a03;
  a03=(a27*a24);
  a19=(a14*a33);
  a03=(a03-a19);
  a01=(a16*a01);
  a03=(a03+a01);
  if (res[1]!=0) res[1][12]=a03;
  a03=(a27*a42);
  a01=(a14*a26);
  a03=(a03+a01);
  a39=(a16*a39);
  a03=(a03+a39);
  a03=(-a03);
  if (res[1]!=0) res[1][13]=a03;
  a03=(a27*a43);
  a39=(a14*a28);
  a03=(a03+a39);
  a07=(a16*a07);
  a03=(a03+a07);
  a03=(-a03);
  if (res[1]!=0) res[1][14]=a03;
  a33=(a11*a33);
  a24=(a24+a33);
  if (res[1]!=0) res[1][15]=a24;
  a26=(a11*a26);
  a26=(a26-a42);
  if (res[1]!=0) res[1][16]=a26;
  a28=(a11*a28);
  a28=(a28-a43);
  if (res[1]!=0) res[1][17]=a28;
  a28=NNOSC_M(sin)(a05);
  a43=(a21*a28);
  a05=NNOSC_M(cos)(a05);
  a26=(a25*a05);
  a43=(a43+a26);
  a26=(a31*a43);
  a42=(a21*a05);
  a24=(a25*a28);
  a42=(a42-a24);
  a24=(a36*a42);
  a26=(a26+a24);
  a24=(a41*a26);
  a33=(a22*a42);
  a03=(a32*a42);
  a43=(a35*a43);
  a03=(a03-a43);
  a43=(a40*a03);
  a33=(a33+a43);
  a24=(a24-a33);
  a33=(a38*a24);
  a43=(a11*a42);
  a43=(a03-a43);
  a07=(a37*a43);
  a33=(a33-a07);
  a26=(a22*a26);
  a42=(a02*a42);
  a03=(a29*a03);
  a42=(a42+a03);
  a26=(a26+a42);
  a42=(a14*a26);
  a33=(a33-a42);
  if (res[1]!=0) res[1][18]=a33;
  a33=(a00*a05);
  a42=(a23*a28);
  a33=(a33-a42);
  a42=(a31*a33);
  a03=(a00*a28);
  a07=(a23*a05);
  a03=(a03+a07);
  a07=(a36*a03);
  a42=(a42-a07);
  a07=(a22*a42);
  a39=(a32*a03);
  a33=(a35*a33);
  a39=(a39+a33);
  a33=(a29*a39);
  a01=(a02*a03);
  a33=(a33+a01);
  a07=(a07-a33);
  a33=(a14*a07);
  a01=(a40*a39);
  a19=(a22*a03);
  a01=(a01+a19);
  a42=(a41*a42);
  a01=(a01+a42);
  a42=(a38*a01);
  a03=(a11*a03);
  a39=(a39-a03);
  a03=(a37*a39);
  a42=(a42+a03);
  a33=(a33-a42);
  if (res[1]!=0) res[1][19]=a33;
  a33=(a08*a05);
  a42=(a12*a28);
  a33=(a33-a42);
  a42=(a31*a33);
  a28=(a08*a28);
  a05=(a12*a05);
  a28=(a28+a05);
  a05=(a36*a28);
  a42=(a42-a05);
  a05=(a22*a42);
  a03=(a32*a28);
  a33=(a35*a33);
  a03=(a03+a33);
  a33=(a29*a03);
  a19=(a02*a28);
  a33=(a33+a19);
  a05=(a05-a33);
  a33=(a14*a05);
  a19=(a40*a03);
  a13=(a22*a28);
  a19=(a19+a13);
  a42=(a41*a42);
  a19=(a19+a42);
  a42=(a38*a19);
  a28=(a11*a28);
  a03=(a03-a28);
  a28=(a37*a03);
  a42=(a42+a28);
  a33=(a33-a42);
  if (res[1]!=0) res[1][20]=a33;
  a33=(a27*a24);
  a42=(a14*a43);
  a33=(a33-a42);
  a26=(a16*a26);
  a33=(a33+a26);
  if (res[1]!=0) res[1][21]=a33;
  a33=(a27*a01);
  a26=(a14*a39);
  a33=(a33+a26);
  a07=(a16*a07);
  a33=(a33+a07);
  a33=(-a33);
  if (res[1]!=0) res[1][22]=a33;
  a33=(a27*a19);
  a07=(a14*a03);
  a33=(a33+a07);
  a05=(a16*a05);
  a33=(a33+a05);
  a33=(-a33);
  if (res[1]!=0) res[1][23]=a33;
  a43=(a11*a43);
  a24=(a24+a43);
  if (res[1]!=0) res[1][24]=a24;
  a39=(a11*a39);
  a39=(a39-a01);
  if (res[1]!=0) res[1][25]=a39;
  a03=(a11*a03);
  a03=(a03-a19);
  if (res[1]!=0) res[1][26]=a03;
  a03=(a21*a06);
  a19=(a25*a15);
  a03=(a03-a19);
  a19=NNOSC_M(sin)(a30);
  a39=(a03*a19);
  a21=(a21*a15);
  a25=(a25*a06);
  a21=(a21+a25);
  a30=NNOSC_M(cos)(a30);
  a25=(a11*a30);
  a01=(a21*a25);
  a24=(a17*a30);
  a01=(a01+a24);
  a39=(a39+a01);
  a01=(a41*a39);
  a24=(a18*a30);
  a24=(a30+a24);
  a43=(a03*a24);
  a33=(a11*a19);
  a05=(a21*a33);
  a07=(a17*a19);
  a05=(a05+a07);
  a43=(a43-a05);
  a05=(a40*a43);
  a01=(a01-a05);
  a05=(a38*a01);
  a07=(a37*a43);
  a05=(a05-a07);
  a39=(a22*a39);
  a07=(a29*a43);
  a39=(a39+a07);
  a07=(a14*a39);
  a05=(a05-a07);
  if (res[1]!=0) res[1][27]=a05;
  a05=(a00*a06);
  a07=(a23*a15);
  a05=(a05-a07);
  a07=(a05*a25);
  a26=(a09*a30);
  a07=(a07+a26);
  a23=(a23*a06);
  a00=(a00*a15);
  a23=(a23+a00);
  a00=(a23*a19);
  a07=(a07-a00);
  a00=(a22*a07);
  a26=(a05*a33);
  a42=(a09*a19);
  a26=(a26+a42);
  a42=(a23*a24);
  a26=(a26+a42);
  a42=(a29*a26);
  a00=(a00-a42);
  a42=(a14*a00);
  a28=(a40*a26);
  a07=(a41*a07);
  a28=(a28+a07);
  a07=(a38*a28);
  a13=(a37*a26);
  a07=(a07+a13);
  a42=(a42-a07);
  if (res[1]!=0) res[1][28]=a42;
  a42=(a08*a06);
  a07=(a12*a15);
  a42=(a42-a07);
  a25=(a42*a25);
  a30=(a11*a30);
  a25=(a25-a30);
  a12=(a12*a06);
  a08=(a08*a15);
  a12=(a12+a08);
  a08=(a12*a19);
  a25=(a25-a08);
  a08=(a22*a25);
  a19=(a11*a19);
  a33=(a42*a33);
  a19=(a19-a33);
  a24=(a12*a24);
  a19=(a19-a24);
  a24=(a29*a19);
  a08=(a08+a24);
  a24=(a14*a08);
  a33=(a40*a19);
  a25=(a41*a25);
  a33=(a33-a25);
  a25=(a38*a33);
  a37=(a37*a19);
  a25=(a25+a37);
  a24=(a24+a25);
  if (res[1]!=0) res[1][29]=a24;
  a24=(a27*a01);
  a25=(a14*a43);
  a24=(a24-a25);
  a39=(a16*a39);
  a24=(a24+a39);
  if (res[1]!=0) res[1][30]=a24;
  a24=(a27*a28);
  a39=(a14*a26);
  a24=(a24+a39);
  a00=(a16*a00);
  a24=(a24+a00);
  a24=(-a24);
  if (res[1]!=0) res[1][31]=a24;
  a24=(a27*a33);
  a00=(a14*a19);
  a24=(a24+a00);
  a08=(a16*a08);
  a24=(a24-a08);
  if (res[1]!=0) res[1][32]=a24;
  a43=(a11*a43);
  a01=(a01+a43);
  if (res[1]!=0) res[1][33]=a01;
  a26=(a11*a26);
  a26=(a26-a28);
  if (res[1]!=0) res[1][34]=a26;
  a19=(a11*a19);
  a33=(a33-a19);
  if (res[1]!=0) res[1][35]=a33;
  a33=(a11*a17);
  a33=(a33-a21);
  a19=NNOSC_M(cos)(a10);
  a26=(a33*a19);
  a28=(a03*a35);
  a01=(a21*a32);
  a43=(a17*a31);
  a01=(a01+a43);
  a28=(a28+a01);
  a01=(a11*a19);
  a43=(a28*a01);
  a26=(a26-a43);
  a03=(a03*a31);
  a21=(a21*a36);
  a17=(a17*a34);
  a21=(a21+a17);
  a03=(a03-a21);
  a10=NNOSC_M(sin)(a10);
  a21=(a03*a10);
  a26=(a26-a21);
  a21=(a14*a26);
  a17=(a11*a10);
  a43=(a28*a17);
  a24=(a33*a10);
  a43=(a43-a24);
  a24=(a18*a19);
  a24=(a19+a24);
  a08=(a03*a24);
  a43=(a43-a08);
  a08=(a38*a43);
  a21=(a21+a08);
  if (res[1]!=0) res[1][36]=a21;
  a21=(a05*a32);
  a08=(a09*a31);
  a21=(a21+a08);
  a08=(a23*a35);
  a21=(a21-a08);
  a08=(a21*a01);
  a00=(a11*a09);
  a00=(a05-a00);
  a39=(a00*a19);
  a08=(a08+a39);
  a23=(a23*a31);
  a05=(a05*a36);
  a09=(a09*a34);
  a05=(a05+a09);
  a23=(a23+a05);
  a05=(a23*a10);
  a08=(a08-a05);
  a05=(a14*a08);
  a09=(a21*a17);
  a39=(a00*a10);
  a09=(a09+a39);
  a39=(a23*a24);
  a09=(a09+a39);
  a39=(a38*a09);
  a05=(a05-a39);
  if (res[1]!=0) res[1][37]=a05;
  a32=(a42*a32);
  a05=(a11*a31);
  a32=(a32-a05);
  a35=(a12*a35);
  a32=(a32-a35);
  a01=(a32*a01);
  a35=(a42+a18);
  a19=(a35*a19);
  a01=(a01+a19);
  a12=(a12*a31);
  a42=(a42*a36);
  a34=(a11*a34);
  a42=(a42-a34);
  a12=(a12+a42);
  a42=(a12*a10);
  a01=(a01-a42);
  a14=(a14*a01);
  a17=(a32*a17);
  a10=(a35*a10);
  a17=(a17+a10);
  a24=(a12*a24);
  a17=(a17+a24);
  a38=(a38*a17);
  a14=(a14-a38);
  if (res[1]!=0) res[1][38]=a14;
  a14=(a27*a43);
  a26=(a16*a26);
  a14=(a14-a26);
  if (res[1]!=0) res[1][39]=a14;
  a14=(a27*a09);
  a08=(a16*a08);
  a14=(a14+a08);
  a14=(-a14);
  if (res[1]!=0) res[1][40]=a14;
  a27=(a27*a17);
  a16=(a16*a01);
  a27=(a27+a16);
  a27=(-a27);
  if (res[1]!=0) res[1][41]=a27;
  if (res[1]!=0) res[1][42]=a43;
  a09=(-a09);
  if (res[1]!=0) res[1][43]=a09;
  a17=(-a17);
  if (res[1]!=0) res[1][44]=a17;
  a17=(a33*a22);
  a09=(a28*a40);
  a17=(a17-a09);
  a09=(a03*a41);
  a17=(a17-a09);
  a09=NNOSC_M(cos)(a04);
  a43=(a11*a09);
  a27=(a17*a43);
  a16=(a11*a33);
  a16=(a28+a16);
  a01=(a16*a09);
  a27=(a27-a01);
  a03=(a03*a22);
  a33=(a33*a02);
  a28=(a28*a29);
  a33=(a33-a28);
  a03=(a03+a33);
  a04=NNOSC_M(sin)(a04);
  a33=(a03*a04);
  a27=(a27-a33);
  if (res[1]!=0) res[1][45]=a27;
  a27=(a21*a40);
  a33=(a00*a22);
  a27=(a27+a33);
  a33=(a23*a41);
  a27=(a27-a33);
  a33=(a27*a43);
  a28=(a11*a00);
  a28=(a28-a21);
  a01=(a28*a09);
  a33=(a33-a01);
  a23=(a23*a22);
  a21=(a21*a29);
  a00=(a00*a02);
  a21=(a21+a00);
  a23=(a23+a21);
  a21=(a23*a04);
  a33=(a33-a21);
  if (res[1]!=0) res[1][46]=a33;
  a40=(a32*a40);
  a33=(a35*a22);
  a40=(a40+a33);
  a41=(a12*a41);
  a40=(a40-a41);
  a43=(a40*a43);
  a41=(a11*a35);
  a41=(a41-a32);
  a33=(a41*a09);
  a43=(a43-a33);
  a12=(a12*a22);
  a32=(a32*a29);
  a35=(a35*a02);
  a32=(a32+a35);
  a12=(a12+a32);
  a32=(a12*a04);
  a43=(a43-a32);
  if (res[1]!=0) res[1][47]=a43;
  a16=(a16*a04);
  a11=(a11*a04);
  a17=(a17*a11);
  a16=(a16-a17);
  a18=(a18*a09);
  a09=(a09+a18);
  a03=(a03*a09);
  a16=(a16-a03);
  if (res[1]!=0) res[1][48]=a16;
  a28=(a28*a04);
  a27=(a27*a11);
  a28=(a28-a27);
  a23=(a23*a09);
  a28=(a28-a23);
  if (res[1]!=0) res[1][49]=a28;
  a41=(a41*a04);
  a40=(a40*a11);
  a41=(a41-a40);
  a12=(a12*a09);
  a41=(a41-a12);
  if (res[1]!=0) res[1][50]=a41;
  if (res[1]!=0) res[1][51]=a20;
  if (res[1]!=0) res[1][52]=a20;
  if (res[1]!=0) res[1][53]=a20;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pose_jac_q(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_pose_jac_q_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_pose_jac_q_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_pose_jac_q_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_pose_jac_q_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_pose_jac_q_n_in(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_int puma560_pose_jac_q_n_out(void) { return 2;}

CASADI_SYMBOL_EXPORT casadi_real puma560_pose_jac_q_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pose_jac_q_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_pose_jac_q_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "dp_dq";
    case 1: return "dR_dq";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pose_jac_q_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_pose_jac_q_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s1;
    case 1: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_pose_jac_q_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1;
  if (sz_res) *sz_res = 2;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_pose_jac_q_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 1*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 2*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



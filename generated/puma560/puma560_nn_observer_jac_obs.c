/* How to prefix internal symbols */
#ifdef CASADI_CODEGEN_PREFIX
  #define CASADI_NAMESPACE_CONCAT(NS, ID) _CASADI_NAMESPACE_CONCAT(NS, ID)
  #define _CASADI_NAMESPACE_CONCAT(NS, ID) NS ## ID
  #define CASADI_PREFIX(ID) CASADI_NAMESPACE_CONCAT(CODEGEN_PREFIX, ID)
#else
  #define CASADI_PREFIX(ID) puma560_nn_observer_jac_obs_ ## ID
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
CASADI_SYMBOL_EXPORT void puma560_nn_observer_jac_obs_casadi_version(int* major, int* minor, int* patch) {
  (void)major; (void)minor; (void)patch;
  *major = 3;
  *minor = 8;
  *patch = 2;
}
CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs_casadi_int_size(void) { return (int) sizeof(casadi_int); }
CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs_casadi_real_size(void) { return (int) sizeof(casadi_real); }

static const casadi_int casadi_s0[3] = {6, 1, 1};
static const casadi_int casadi_s1[3] = {18, 1, 1};
static const casadi_int casadi_s2[3] = {30, 1, 1};
static const casadi_int casadi_s3[3] = {18, 18, 1};

/* puma560_nn_observer_jac_obs:(q_m[6],obs[18],ref[18],gain[30])->(dobs_dot_dobs[18x18]) */
static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem) {
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  casadi_real a0, a1, a2, a3, a4, a5, a6, a7, a8, a9;
  a0=arg[3]? arg[3][18] : 0;
  a1=arg[3]? arg[3][12] : 0;
  a2=(a0+a1);
  a3=(-a2);
  if (res[0]!=0) res[0][0]=a3;
  a3=0.;
  if (res[0]!=0) res[0][1]=a3;
  if (res[0]!=0) res[0][2]=a3;
  if (res[0]!=0) res[0][3]=a3;
  if (res[0]!=0) res[0][4]=a3;
  if (res[0]!=0) res[0][5]=a3;
  a4=arg[3]? arg[3][0] : 0;
  a2=(a4*a2);
  a0=(a0*a1);
  a2=(a2-a0);
  if (res[0]!=0) res[0][6]=a2;
  if (res[0]!=0) res[0][7]=a3;
  if (res[0]!=0) res[0][8]=a3;
  if (res[0]!=0) res[0][9]=a3;
  if (res[0]!=0) res[0][10]=a3;
  if (res[0]!=0) res[0][11]=a3;
  if (res[0]!=0) res[0][12]=a3;
  if (res[0]!=0) res[0][13]=a3;
  if (res[0]!=0) res[0][14]=a3;
  if (res[0]!=0) res[0][15]=a3;
  if (res[0]!=0) res[0][16]=a3;
  if (res[0]!=0) res[0][17]=a3;
  if (res[0]!=0) res[0][18]=a3;
  a2=arg[3]? arg[3][19] : 0;
  a0=arg[3]? arg[3][13] : 0;
  a1=(a2+a0);
  a5=(-a1);
  if (res[0]!=0) res[0][19]=a5;
  if (res[0]!=0) res[0][20]=a3;
  if (res[0]!=0) res[0][21]=a3;
  if (res[0]!=0) res[0][22]=a3;
  if (res[0]!=0) res[0][23]=a3;
  if (res[0]!=0) res[0][24]=a3;
  a5=arg[3]? arg[3][1] : 0;
  a1=(a5*a1);
  a2=(a2*a0);
  a1=(a1-a2);
  if (res[0]!=0) res[0][25]=a1;
  if (res[0]!=0) res[0][26]=a3;
  if (res[0]!=0) res[0][27]=a3;
  if (res[0]!=0) res[0][28]=a3;
  if (res[0]!=0) res[0][29]=a3;
  if (res[0]!=0) res[0][30]=a3;
  if (res[0]!=0) res[0][31]=a3;
  if (res[0]!=0) res[0][32]=a3;
  if (res[0]!=0) res[0][33]=a3;
  if (res[0]!=0) res[0][34]=a3;
  if (res[0]!=0) res[0][35]=a3;
  if (res[0]!=0) res[0][36]=a3;
  if (res[0]!=0) res[0][37]=a3;
  a1=arg[3]? arg[3][20] : 0;
  a2=arg[3]? arg[3][14] : 0;
  a0=(a1+a2);
  a6=(-a0);
  if (res[0]!=0) res[0][38]=a6;
  if (res[0]!=0) res[0][39]=a3;
  if (res[0]!=0) res[0][40]=a3;
  if (res[0]!=0) res[0][41]=a3;
  if (res[0]!=0) res[0][42]=a3;
  if (res[0]!=0) res[0][43]=a3;
  a6=arg[3]? arg[3][2] : 0;
  a0=(a6*a0);
  a1=(a1*a2);
  a0=(a0-a1);
  if (res[0]!=0) res[0][44]=a0;
  if (res[0]!=0) res[0][45]=a3;
  if (res[0]!=0) res[0][46]=a3;
  if (res[0]!=0) res[0][47]=a3;
  if (res[0]!=0) res[0][48]=a3;
  if (res[0]!=0) res[0][49]=a3;
  if (res[0]!=0) res[0][50]=a3;
  if (res[0]!=0) res[0][51]=a3;
  if (res[0]!=0) res[0][52]=a3;
  if (res[0]!=0) res[0][53]=a3;
  if (res[0]!=0) res[0][54]=a3;
  if (res[0]!=0) res[0][55]=a3;
  if (res[0]!=0) res[0][56]=a3;
  a0=arg[3]? arg[3][21] : 0;
  a1=arg[3]? arg[3][15] : 0;
  a2=(a0+a1);
  a7=(-a2);
  if (res[0]!=0) res[0][57]=a7;
  if (res[0]!=0) res[0][58]=a3;
  if (res[0]!=0) res[0][59]=a3;
  if (res[0]!=0) res[0][60]=a3;
  if (res[0]!=0) res[0][61]=a3;
  if (res[0]!=0) res[0][62]=a3;
  a7=arg[3]? arg[3][3] : 0;
  a2=(a7*a2);
  a0=(a0*a1);
  a2=(a2-a0);
  if (res[0]!=0) res[0][63]=a2;
  if (res[0]!=0) res[0][64]=a3;
  if (res[0]!=0) res[0][65]=a3;
  if (res[0]!=0) res[0][66]=a3;
  if (res[0]!=0) res[0][67]=a3;
  if (res[0]!=0) res[0][68]=a3;
  if (res[0]!=0) res[0][69]=a3;
  if (res[0]!=0) res[0][70]=a3;
  if (res[0]!=0) res[0][71]=a3;
  if (res[0]!=0) res[0][72]=a3;
  if (res[0]!=0) res[0][73]=a3;
  if (res[0]!=0) res[0][74]=a3;
  if (res[0]!=0) res[0][75]=a3;
  a2=arg[3]? arg[3][22] : 0;
  a0=arg[3]? arg[3][16] : 0;
  a1=(a2+a0);
  a8=(-a1);
  if (res[0]!=0) res[0][76]=a8;
  if (res[0]!=0) res[0][77]=a3;
  if (res[0]!=0) res[0][78]=a3;
  if (res[0]!=0) res[0][79]=a3;
  if (res[0]!=0) res[0][80]=a3;
  if (res[0]!=0) res[0][81]=a3;
  a8=arg[3]? arg[3][4] : 0;
  a1=(a8*a1);
  a2=(a2*a0);
  a1=(a1-a2);
  if (res[0]!=0) res[0][82]=a1;
  if (res[0]!=0) res[0][83]=a3;
  if (res[0]!=0) res[0][84]=a3;
  if (res[0]!=0) res[0][85]=a3;
  if (res[0]!=0) res[0][86]=a3;
  if (res[0]!=0) res[0][87]=a3;
  if (res[0]!=0) res[0][88]=a3;
  if (res[0]!=0) res[0][89]=a3;
  if (res[0]!=0) res[0][90]=a3;
  if (res[0]!=0) res[0][91]=a3;
  if (res[0]!=0) res[0][92]=a3;
  if (res[0]!=0) res[0][93]=a3;
  if (res[0]!=0) res[0][94]=a3;
  a1=arg[3]? arg[3][23] : 0;
  a2=arg[3]? arg[3][17] : 0;
  a0=(a1+a2);
  a9=(-a0);
  if (res[0]!=0) res[0][95]=a9;
  if (res[0]!=0) res[0][96]=a3;
  if (res[0]!=0) res[0][97]=a3;
  if (res[0]!=0) res[0][98]=a3;
  if (res[0]!=0) res[0][99]=a3;
  if (res[0]!=0) res[0][100]=a3;
  a9=arg[3]? arg[3][5] : 0;
  a0=(a9*a0);
  a1=(a1*a2);
  a0=(a0-a1);
  if (res[0]!=0) res[0][101]=a0;
  if (res[0]!=0) res[0][102]=a3;
  if (res[0]!=0) res[0][103]=a3;
  if (res[0]!=0) res[0][104]=a3;
  if (res[0]!=0) res[0][105]=a3;
  if (res[0]!=0) res[0][106]=a3;
  if (res[0]!=0) res[0][107]=a3;
  a0=1.;
  if (res[0]!=0) res[0][108]=a0;
  if (res[0]!=0) res[0][109]=a3;
  if (res[0]!=0) res[0][110]=a3;
  if (res[0]!=0) res[0][111]=a3;
  if (res[0]!=0) res[0][112]=a3;
  if (res[0]!=0) res[0][113]=a3;
  a4=(-a4);
  if (res[0]!=0) res[0][114]=a4;
  if (res[0]!=0) res[0][115]=a3;
  if (res[0]!=0) res[0][116]=a3;
  if (res[0]!=0) res[0][117]=a3;
  if (res[0]!=0) res[0][118]=a3;
  if (res[0]!=0) res[0][119]=a3;
  if (res[0]!=0) res[0][120]=a3;
  if (res[0]!=0) res[0][121]=a3;
  if (res[0]!=0) res[0][122]=a3;
  if (res[0]!=0) res[0][123]=a3;
  if (res[0]!=0) res[0][124]=a3;
  if (res[0]!=0) res[0][125]=a3;
  if (res[0]!=0) res[0][126]=a3;
  if (res[0]!=0) res[0][127]=a0;
  if (res[0]!=0) res[0][128]=a3;
  if (res[0]!=0) res[0][129]=a3;
  if (res[0]!=0) res[0][130]=a3;
  if (res[0]!=0) res[0][131]=a3;
  if (res[0]!=0) res[0][132]=a3;
  a5=(-a5);
  if (res[0]!=0) res[0][133]=a5;
  if (res[0]!=0) res[0][134]=a3;
  if (res[0]!=0) res[0][135]=a3;
  if (res[0]!=0) res[0][136]=a3;
  if (res[0]!=0) res[0][137]=a3;
  if (res[0]!=0) res[0][138]=a3;
  if (res[0]!=0) res[0][139]=a3;
  if (res[0]!=0) res[0][140]=a3;
  if (res[0]!=0) res[0][141]=a3;
  if (res[0]!=0) res[0][142]=a3;
  if (res[0]!=0) res[0][143]=a3;
  if (res[0]!=0) res[0][144]=a3;
  if (res[0]!=0) res[0][145]=a3;
  if (res[0]!=0) res[0][146]=a0;
  if (res[0]!=0) res[0][147]=a3;
  if (res[0]!=0) res[0][148]=a3;
  if (res[0]!=0) res[0][149]=a3;
  if (res[0]!=0) res[0][150]=a3;
  if (res[0]!=0) res[0][151]=a3;
  a6=(-a6);
  if (res[0]!=0) res[0][152]=a6;
  if (res[0]!=0) res[0][153]=a3;
  if (res[0]!=0) res[0][154]=a3;
  if (res[0]!=0) res[0][155]=a3;
  if (res[0]!=0) res[0][156]=a3;
  if (res[0]!=0) res[0][157]=a3;
  if (res[0]!=0) res[0][158]=a3;
  if (res[0]!=0) res[0][159]=a3;
  if (res[0]!=0) res[0][160]=a3;
  if (res[0]!=0) res[0][161]=a3;
  if (res[0]!=0) res[0][162]=a3;
  if (res[0]!=0) res[0][163]=a3;
  if (res[0]!=0) res[0][164]=a3;
  if (res[0]!=0) res[0][165]=a0;
  if (res[0]!=0) res[0][166]=a3;
  if (res[0]!=0) res[0][167]=a3;
  if (res[0]!=0) res[0][168]=a3;
  if (res[0]!=0) res[0][169]=a3;
  if (res[0]!=0) res[0][170]=a3;
  a7=(-a7);
  if (res[0]!=0) res[0][171]=a7;
  if (res[0]!=0) res[0][172]=a3;
  if (res[0]!=0) res[0][173]=a3;
  if (res[0]!=0) res[0][174]=a3;
  if (res[0]!=0) res[0][175]=a3;
  if (res[0]!=0) res[0][176]=a3;
  if (res[0]!=0) res[0][177]=a3;
  if (res[0]!=0) res[0][178]=a3;
  if (res[0]!=0) res[0][179]=a3;
  if (res[0]!=0) res[0][180]=a3;
  if (res[0]!=0) res[0][181]=a3;
  if (res[0]!=0) res[0][182]=a3;
  if (res[0]!=0) res[0][183]=a3;
  if (res[0]!=0) res[0][184]=a0;
  if (res[0]!=0) res[0][185]=a3;
  if (res[0]!=0) res[0][186]=a3;
  if (res[0]!=0) res[0][187]=a3;
  if (res[0]!=0) res[0][188]=a3;
  if (res[0]!=0) res[0][189]=a3;
  a8=(-a8);
  if (res[0]!=0) res[0][190]=a8;
  if (res[0]!=0) res[0][191]=a3;
  if (res[0]!=0) res[0][192]=a3;
  if (res[0]!=0) res[0][193]=a3;
  if (res[0]!=0) res[0][194]=a3;
  if (res[0]!=0) res[0][195]=a3;
  if (res[0]!=0) res[0][196]=a3;
  if (res[0]!=0) res[0][197]=a3;
  if (res[0]!=0) res[0][198]=a3;
  if (res[0]!=0) res[0][199]=a3;
  if (res[0]!=0) res[0][200]=a3;
  if (res[0]!=0) res[0][201]=a3;
  if (res[0]!=0) res[0][202]=a3;
  if (res[0]!=0) res[0][203]=a0;
  if (res[0]!=0) res[0][204]=a3;
  if (res[0]!=0) res[0][205]=a3;
  if (res[0]!=0) res[0][206]=a3;
  if (res[0]!=0) res[0][207]=a3;
  if (res[0]!=0) res[0][208]=a3;
  a9=(-a9);
  if (res[0]!=0) res[0][209]=a9;
  if (res[0]!=0) res[0][210]=a3;
  if (res[0]!=0) res[0][211]=a3;
  if (res[0]!=0) res[0][212]=a3;
  if (res[0]!=0) res[0][213]=a3;
  if (res[0]!=0) res[0][214]=a3;
  if (res[0]!=0) res[0][215]=a3;
  if (res[0]!=0) res[0][216]=a3;
  if (res[0]!=0) res[0][217]=a3;
  if (res[0]!=0) res[0][218]=a3;
  if (res[0]!=0) res[0][219]=a3;
  if (res[0]!=0) res[0][220]=a3;
  if (res[0]!=0) res[0][221]=a3;
  if (res[0]!=0) res[0][222]=a3;
  if (res[0]!=0) res[0][223]=a3;
  if (res[0]!=0) res[0][224]=a3;
  if (res[0]!=0) res[0][225]=a3;
  if (res[0]!=0) res[0][226]=a3;
  if (res[0]!=0) res[0][227]=a3;
  if (res[0]!=0) res[0][228]=a3;
  if (res[0]!=0) res[0][229]=a3;
  if (res[0]!=0) res[0][230]=a3;
  if (res[0]!=0) res[0][231]=a3;
  if (res[0]!=0) res[0][232]=a3;
  if (res[0]!=0) res[0][233]=a3;
  if (res[0]!=0) res[0][234]=a3;
  if (res[0]!=0) res[0][235]=a3;
  if (res[0]!=0) res[0][236]=a3;
  if (res[0]!=0) res[0][237]=a3;
  if (res[0]!=0) res[0][238]=a3;
  if (res[0]!=0) res[0][239]=a3;
  if (res[0]!=0) res[0][240]=a3;
  if (res[0]!=0) res[0][241]=a3;
  if (res[0]!=0) res[0][242]=a3;
  if (res[0]!=0) res[0][243]=a3;
  if (res[0]!=0) res[0][244]=a3;
  if (res[0]!=0) res[0][245]=a3;
  if (res[0]!=0) res[0][246]=a3;
  if (res[0]!=0) res[0][247]=a3;
  if (res[0]!=0) res[0][248]=a3;
  if (res[0]!=0) res[0][249]=a3;
  if (res[0]!=0) res[0][250]=a3;
  if (res[0]!=0) res[0][251]=a3;
  if (res[0]!=0) res[0][252]=a3;
  if (res[0]!=0) res[0][253]=a3;
  if (res[0]!=0) res[0][254]=a3;
  if (res[0]!=0) res[0][255]=a3;
  if (res[0]!=0) res[0][256]=a3;
  if (res[0]!=0) res[0][257]=a3;
  if (res[0]!=0) res[0][258]=a3;
  if (res[0]!=0) res[0][259]=a3;
  if (res[0]!=0) res[0][260]=a3;
  if (res[0]!=0) res[0][261]=a3;
  if (res[0]!=0) res[0][262]=a3;
  if (res[0]!=0) res[0][263]=a3;
  if (res[0]!=0) res[0][264]=a3;
  if (res[0]!=0) res[0][265]=a3;
  if (res[0]!=0) res[0][266]=a3;
  if (res[0]!=0) res[0][267]=a3;
  if (res[0]!=0) res[0][268]=a3;
  if (res[0]!=0) res[0][269]=a3;
  if (res[0]!=0) res[0][270]=a3;
  if (res[0]!=0) res[0][271]=a3;
  if (res[0]!=0) res[0][272]=a3;
  if (res[0]!=0) res[0][273]=a3;
  if (res[0]!=0) res[0][274]=a3;
  if (res[0]!=0) res[0][275]=a3;
  if (res[0]!=0) res[0][276]=a3;
  if (res[0]!=0) res[0][277]=a3;
  if (res[0]!=0) res[0][278]=a3;
  if (res[0]!=0) res[0][279]=a3;
  if (res[0]!=0) res[0][280]=a3;
  if (res[0]!=0) res[0][281]=a3;
  if (res[0]!=0) res[0][282]=a3;
  if (res[0]!=0) res[0][283]=a3;
  if (res[0]!=0) res[0][284]=a3;
  if (res[0]!=0) res[0][285]=a3;
  if (res[0]!=0) res[0][286]=a3;
  if (res[0]!=0) res[0][287]=a3;
  if (res[0]!=0) res[0][288]=a3;
  if (res[0]!=0) res[0][289]=a3;
  if (res[0]!=0) res[0][290]=a3;
  if (res[0]!=0) res[0][291]=a3;
  if (res[0]!=0) res[0][292]=a3;
  if (res[0]!=0) res[0][293]=a3;
  if (res[0]!=0) res[0][294]=a3;
  if (res[0]!=0) res[0][295]=a3;
  if (res[0]!=0) res[0][296]=a3;
  if (res[0]!=0) res[0][297]=a3;
  if (res[0]!=0) res[0][298]=a3;
  if (res[0]!=0) res[0][299]=a3;
  if (res[0]!=0) res[0][300]=a3;
  if (res[0]!=0) res[0][301]=a3;
  if (res[0]!=0) res[0][302]=a3;
  if (res[0]!=0) res[0][303]=a3;
  if (res[0]!=0) res[0][304]=a3;
  if (res[0]!=0) res[0][305]=a3;
  if (res[0]!=0) res[0][306]=a3;
  if (res[0]!=0) res[0][307]=a3;
  if (res[0]!=0) res[0][308]=a3;
  if (res[0]!=0) res[0][309]=a3;
  if (res[0]!=0) res[0][310]=a3;
  if (res[0]!=0) res[0][311]=a3;
  if (res[0]!=0) res[0][312]=a3;
  if (res[0]!=0) res[0][313]=a3;
  if (res[0]!=0) res[0][314]=a3;
  if (res[0]!=0) res[0][315]=a3;
  if (res[0]!=0) res[0][316]=a3;
  if (res[0]!=0) res[0][317]=a3;
  if (res[0]!=0) res[0][318]=a3;
  if (res[0]!=0) res[0][319]=a3;
  if (res[0]!=0) res[0][320]=a3;
  if (res[0]!=0) res[0][321]=a3;
  if (res[0]!=0) res[0][322]=a3;
  if (res[0]!=0) res[0][323]=a3;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs(const casadi_real** arg, casadi_real** res, casadi_int* iw, casadi_real* w, int mem){
  (void)arg; (void)res; (void)iw; (void)w; (void)mem;
  return casadi_f0(arg, res, iw, w, mem);
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs_checkout(void) {
  return 0;
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_jac_obs_release(int mem) {
  (void)mem;
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_jac_obs_incref(void) {
}

CASADI_SYMBOL_EXPORT void puma560_nn_observer_jac_obs_decref(void) {
}

CASADI_SYMBOL_EXPORT casadi_int puma560_nn_observer_jac_obs_n_in(void) { return 4;}

CASADI_SYMBOL_EXPORT casadi_int puma560_nn_observer_jac_obs_n_out(void) { return 1;}

CASADI_SYMBOL_EXPORT casadi_real puma560_nn_observer_jac_obs_default_in(casadi_int i) {
  (void)i;
  switch (i) {
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_nn_observer_jac_obs_name_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "q_m";
    case 1: return "obs";
    case 2: return "ref";
    case 3: return "gain";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const char* puma560_nn_observer_jac_obs_name_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return "dobs_dot_dobs";
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_nn_observer_jac_obs_sparsity_in(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s0;
    case 1: return casadi_s1;
    case 2: return casadi_s1;
    case 3: return casadi_s2;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT const casadi_int* puma560_nn_observer_jac_obs_sparsity_out(casadi_int i) {
  (void)i;
  switch (i) {
    case 0: return casadi_s3;
    default: return 0;
  }
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs_work(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4;
  if (sz_res) *sz_res = 1;
  if (sz_iw) *sz_iw = 0;
  if (sz_w) *sz_w = 0;
  return 0;
}

CASADI_SYMBOL_EXPORT int puma560_nn_observer_jac_obs_work_bytes(casadi_int *sz_arg, casadi_int* sz_res, casadi_int *sz_iw, casadi_int *sz_w) {
  (void)sz_arg; (void)sz_res; (void)sz_iw; (void)sz_w;
  if (sz_arg) *sz_arg = 4*sizeof(const casadi_real*);
  if (sz_res) *sz_res = 1*sizeof(casadi_real*);
  if (sz_iw) *sz_iw = 0*sizeof(casadi_int);
  if (sz_w) *sz_w = 0*sizeof(casadi_real);
  return 0;
}



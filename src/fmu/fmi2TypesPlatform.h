/* fmi2TypesPlatform.h: the basic types of FMI 2.0 (Functional Mock-up Interface
 * for Model Exchange and Co-Simulation 2.0, Modelica Association, 2014; 2.0.2,
 * 2020: section 2.1.2), written for hydlua from the published standard: the
 * names, the "default" platform's types and the boolean values it specifies. */
#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

#define fmi2TypesPlatform "default"

typedef void *fmi2Component;             /* an FMU instance */
typedef void *fmi2ComponentEnvironment;  /* the importer's, passed back to its callbacks */
typedef void *fmi2FMUstate;              /* a saved internal state */
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

#endif

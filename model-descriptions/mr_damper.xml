<?xml version="1.0" encoding="UTF-8"?>
<!--
  mr_damper: a group of n_devices identical MR dampers in one storey (thesis §2.2.2).
  Written by hand: the contract. tests/contract_mr_damper.rs checks it against the
  variable table of fmus/mr-damper-fmu/src/variables.rs.
  Models: 1 modified Bouc-Wen (Spencer et al. 1997, eq. 2-4), 2 Bouc-Wen (eq. 2-3),
  3 Bingham (eq. 2-2 with the filtered voltage u). Defaults: the 1000 kN damper of Table 2-1.
  Sign: force > 0 resists positive v. Inputs are held over each communication step.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="mr_damper"
  guid="{1389c5ca-ba7e-43d9-be64-cdbccd16bd1b}"
  description="Group of identical MR dampers: modified Bouc-Wen, Bouc-Wen or Bingham model with a first-order voltage filter"
  generationTool="hand-written"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="mr_damper"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/></Unit>
    <Unit name="J"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/></Unit>
    <Unit name="N.s/(m.V)"><BaseUnit m="-2" s="2" A="1"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/></Unit>
    <Unit name="N/(m.V)"><BaseUnit m="-2" s="1" A="1"/></Unit>
    <Unit name="N/(m.V2)"><BaseUnit kg="-1" m="-4" s="4" A="2"/></Unit>
    <Unit name="N/V"><BaseUnit m="-1" s="1" A="1"/></Unit>
    <Unit name="1/m2"><BaseUnit m="-2"/></Unit>
    <Unit name="1/s"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusError" description="Errors (always logged)"/>
    <Category name="logStatusFatal" description="Fatal errors (always logged)"/>
    <Category name="logAll" description="Trace of every fmi2 call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" stepSize="0.005"/>

  <ModelVariables>
    <!-- 1 --><ScalarVariable name="x" valueReference="0" causality="input" variability="continuous" description="Stroke (storey drift) seen by the dampers">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 2 --><ScalarVariable name="v" valueReference="1" causality="input" variability="continuous" description="Stroke velocity (storey drift velocity)">
      <Real unit="m/s" start="0"/></ScalarVariable>
    <!-- 3 --><ScalarVariable name="voltage" valueReference="2" causality="input" variability="continuous" description="Command voltage, clamped to [0, v_max]">
      <Real unit="V" start="0"/></ScalarVariable>

    <!-- 4 --><ScalarVariable name="force" valueReference="10" causality="output" variability="continuous" initial="calculated" description="Total force of the n_devices dampers, positive when resisting positive v">
      <Real unit="N"/></ScalarVariable>
    <!-- 5 --><ScalarVariable name="u" valueReference="11" causality="output" variability="continuous" initial="calculated" description="Filtered (effective) voltage, du/dt = -eta (u - voltage)">
      <Real unit="V"/></ScalarVariable>
    <!-- 6 --><ScalarVariable name="z" valueReference="12" causality="output" variability="continuous" initial="calculated" description="Bouc-Wen evolutionary variable (0 for the Bingham model)">
      <Real unit="m"/></ScalarVariable>
    <!-- 7 --><ScalarVariable name="power" valueReference="13" causality="output" variability="continuous" initial="calculated" description="Mechanical power absorbed by the dampers, force * v">
      <Real unit="W"/></ScalarVariable>
    <!-- 8 --><ScalarVariable name="y" valueReference="14" causality="output" variability="continuous" initial="calculated" description="Internal displacement of the modified Bouc-Wen model (y0 for the others)">
      <Real unit="m"/></ScalarVariable>
    <!-- 9 --><ScalarVariable name="force_per_device" valueReference="15" causality="output" variability="continuous" initial="calculated" description="Force of one damper">
      <Real unit="N"/></ScalarVariable>
    <!-- 10 --><ScalarVariable name="energy" valueReference="16" causality="output" variability="continuous" initial="calculated" description="Energy absorbed by the dampers since the start, integral of force * v">
      <Real unit="J"/></ScalarVariable>

    <!-- 11 --><ScalarVariable name="model" valueReference="0" causality="parameter" variability="fixed" initial="exact" description="Force model: 1 modified Bouc-Wen (Spencer 1997), 2 Bouc-Wen, 3 Bingham">
      <Integer start="1" min="1" max="3"/></ScalarVariable>
    <!-- 12 --><ScalarVariable name="n_devices" valueReference="1" causality="parameter" variability="fixed" initial="exact" description="Number of identical dampers in the storey">
      <Integer start="1" min="1"/></ScalarVariable>

    <!-- 13 --><ScalarVariable name="v_max" valueReference="100" causality="parameter" variability="fixed" initial="exact" description="Saturation voltage">
      <Real unit="V" start="10" min="0"/></ScalarVariable>
    <!-- 14 --><ScalarVariable name="c0a" valueReference="101" causality="parameter" variability="fixed" initial="exact" description="c0 = c0a + c0b u: viscous damping at large velocity">
      <Real unit="N.s/m" start="110000" min="0"/></ScalarVariable>
    <!-- 15 --><ScalarVariable name="c0b" valueReference="102" causality="parameter" variability="fixed" initial="exact" description="Voltage slope of c0">
      <Real unit="N.s/(m.V)" start="114300" min="0"/></ScalarVariable>
    <!-- 16 --><ScalarVariable name="k0" valueReference="103" causality="parameter" variability="fixed" initial="exact" description="Stiffness at large velocity">
      <Real unit="N/m" start="2" min="0"/></ScalarVariable>
    <!-- 17 --><ScalarVariable name="c1a" valueReference="104" causality="parameter" variability="fixed" initial="exact" description="c1 = c1a + c1b u: viscous damping at low velocity (model 1)">
      <Real unit="N.s/m" start="8359200" min="0"/></ScalarVariable>
    <!-- 18 --><ScalarVariable name="c1b" valueReference="105" causality="parameter" variability="fixed" initial="exact" description="Voltage slope of c1 (model 1)">
      <Real unit="N.s/(m.V)" start="7481900" min="0"/></ScalarVariable>
    <!-- 19 --><ScalarVariable name="k1" valueReference="106" causality="parameter" variability="fixed" initial="exact" description="Accumulator stiffness (model 1)">
      <Real unit="N/m" start="9.7" min="0"/></ScalarVariable>
    <!-- 20 --><ScalarVariable name="x0" valueReference="107" causality="parameter" variability="fixed" initial="exact" description="Initial displacement of the accumulator spring (k1 in model 1, k0 in model 2)">
      <Real unit="m" start="0.18"/></ScalarVariable>
    <!-- 21 --><ScalarVariable name="alpha_a" valueReference="108" causality="parameter" variability="fixed" initial="exact" description="alpha = alpha_a + alpha_b u + alpha_c u^2: Bouc-Wen force coefficient">
      <Real unit="N/m" start="46200"/></ScalarVariable>
    <!-- 22 --><ScalarVariable name="alpha_b" valueReference="109" causality="parameter" variability="fixed" initial="exact" description="Voltage slope of alpha">
      <Real unit="N/(m.V)" start="41200"/></ScalarVariable>
    <!-- 23 --><ScalarVariable name="alpha_c" valueReference="110" causality="parameter" variability="fixed" initial="exact" description="Quadratic voltage coefficient of alpha (0 in eq. 2-4)">
      <Real unit="N/(m.V2)" start="0"/></ScalarVariable>
    <!-- 24 --><ScalarVariable name="gamma" valueReference="111" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen shape parameter gamma (unit 1/m^n; 1/m2 for n = 2)">
      <Real unit="1/m2" start="164"/></ScalarVariable>
    <!-- 25 --><ScalarVariable name="beta" valueReference="112" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen shape parameter beta (unit 1/m^n; 1/m2 for n = 2)">
      <Real unit="1/m2" start="164"/></ScalarVariable>
    <!-- 26 --><ScalarVariable name="A" valueReference="113" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen shape parameter A">
      <Real start="1107.2" min="0"/></ScalarVariable>
    <!-- 27 --><ScalarVariable name="n" valueReference="114" causality="parameter" variability="fixed" initial="exact" description="Bouc-Wen exponent n">
      <Real start="2" min="1"/></ScalarVariable>
    <!-- 28 --><ScalarVariable name="eta" valueReference="115" causality="parameter" variability="fixed" initial="exact" description="Rate of the first-order voltage filter (must be > 0)">
      <Real unit="1/s" start="100" min="0"/></ScalarVariable>
    <!-- 29 --><ScalarVariable name="fc" valueReference="116" causality="parameter" variability="fixed" initial="exact" description="Bingham Coulomb force per volt of u (alpha_b z_max)">
      <Real unit="N/V" start="75700"/></ScalarVariable>
    <!-- 30 --><ScalarVariable name="c_bingham" valueReference="117" causality="parameter" variability="fixed" initial="exact" description="Bingham viscous damping (c0a)">
      <Real unit="N.s/m" start="110000" min="0"/></ScalarVariable>
    <!-- 31 --><ScalarVariable name="f0" valueReference="118" causality="parameter" variability="fixed" initial="exact" description="Bingham force offset of the accumulator (-k1 x0)">
      <Real unit="N" start="-1.746"/></ScalarVariable>
    <!-- 32 --><ScalarVariable name="y0" valueReference="119" causality="parameter" variability="fixed" initial="exact" description="Initial internal displacement y (model 1)">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 33 --><ScalarVariable name="z0" valueReference="120" causality="parameter" variability="fixed" initial="exact" description="Initial Bouc-Wen variable z (models 1, 2)">
      <Real unit="m" start="0"/></ScalarVariable>
    <!-- 34 --><ScalarVariable name="u0" valueReference="121" causality="parameter" variability="fixed" initial="exact" description="Initial filtered voltage u">
      <Real unit="V" start="0" min="0"/></ScalarVariable>
    <!-- 35 --><ScalarVariable name="tolerance" valueReference="122" causality="parameter" variability="fixed" initial="exact" description="Relative tolerance of the internal DP5(4) integrator">
      <Real start="1e-9" min="1e-14" max="0.01"/></ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="4" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies="1 2" dependenciesKind="dependent dependent"/>
      <Unknown index="10" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>

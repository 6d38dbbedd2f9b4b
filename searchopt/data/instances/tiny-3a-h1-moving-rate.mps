* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x46
 E  c_e_x47_
 E  c_e_x48_
 E  c_e_x49_
 E  c_e_x50_
 L  c_u_x51_
 E  c_e_x52_
 L  c_u_x53_
 E  c_e_x54_
 L  c_u_x55_
 E  c_e_x56_
 L  c_u_x57_
 E  c_e_x58_
 L  c_u_x59_
 E  c_e_x60_
 L  c_u_x61_
 E  c_e_x62_
 L  c_u_x63_
 E  c_e_x64_
 L  c_u_x65_
 E  c_e_x66_
 L  c_u_x67_
 E  c_e_x68_
 L  c_u_x69_
 E  c_e_x70_
 L  c_u_x71_
 E  c_e_x72_
 L  c_u_x73_
 E  c_e_x74_
 L  c_u_x75_
 L  c_u_x76_
 L  c_u_x77_
 L  c_u_x78_
 L  c_u_x79_
COLUMNS
     x1 c_e_x50_ -1
     x1 c_u_x78_ -1
     x2 c_e_x52_ -1
     x2 c_u_x77_ -1
     x3 c_e_x52_ -1
     x3 c_u_x78_ -1
     x4 c_e_x54_ -1
     x4 c_u_x77_ -1
     x5 c_e_x56_ -1
     x5 c_u_x78_ -1
     x6 c_e_x58_ -1
     x6 c_u_x79_ -1
     x7 c_e_x58_ -1
     x7 c_u_x79_ -1
     x8 c_e_x60_ -1
     x8 c_u_x79_ -1
     x9 c_e_x62_ -1
     x9 c_u_x77_ -1
     x10 c_e_x64_ -1
     x10 c_u_x79_ -1
     x11 c_e_x64_ -1
     x11 c_u_x79_ -1
     x12 c_e_x66_ -1
     x12 c_u_x79_ -1
     x13 c_e_x68_ -1
     x13 c_u_x78_ -1
     x14 c_e_x70_ -1
     x14 c_u_x78_ -1
     x15 c_e_x72_ -1
     x15 c_u_x78_ -1
     x16 c_e_x74_ -1
     x16 c_u_x77_ -1
     x17 x46 -0.072315114587898369
     x17 c_e_x47_ 1
     x17 c_u_x51_ -1
     x17 c_u_x53_ -1
     x17 c_u_x55_ -1
     x17 c_u_x76_ -1
     x18 x46 -0.013150132282549397
     x18 c_e_x47_ 1
     x18 c_u_x57_ -1
     x19 x46 -0.079177970984582569
     x19 c_e_x48_ 1
     x19 c_u_x59_ -1
     x19 c_u_x61_ -1
     x19 c_u_x63_ -1
     x19 c_u_x76_ -1
     x20 x46 -0.046966301363435568
     x20 c_e_x48_ 1
     x20 c_u_x65_ -1
     x20 c_u_x67_ -1
     x21 x46 -0.013150132282549397
     x21 c_e_x49_ 1
     x21 c_u_x69_ -1
     x22 x46 -0.062964207202960698
     x22 c_e_x49_ 1
     x22 c_u_x71_ -1
     x22 c_u_x73_ -1
     x22 c_u_x75_ -1
     x22 c_u_x76_ -1
     x23 c_e_x50_ 1
     x23 c_u_x51_ 1
     x24 c_e_x52_ 1
     x24 c_u_x53_ 1
     x25 c_e_x54_ 1
     x25 c_u_x55_ 1
     x26 c_e_x56_ 1
     x26 c_u_x57_ 1
     x27 c_e_x58_ 1
     x27 c_u_x59_ 1
     x28 c_e_x60_ 1
     x28 c_u_x61_ 1
     x29 c_e_x62_ 1
     x29 c_u_x63_ 1
     x30 c_e_x64_ 1
     x30 c_u_x65_ 1
     x31 c_e_x66_ 1
     x31 c_u_x67_ 1
     x32 c_e_x68_ 1
     x32 c_u_x69_ 1
     x33 c_e_x70_ 1
     x33 c_u_x71_ 1
     x34 c_e_x72_ 1
     x34 c_u_x73_ 1
     x35 c_e_x74_ 1
     x35 c_u_x75_ 1
     x36 x46 0.021430363076157449
     x36 c_u_x76_ 1
     x36 c_u_x77_ 1
     x37 x46 0.0029812628456395381
     x37 c_u_x77_ 1
     x38 x46 0.00041473530444657299
     x38 c_u_x77_ 1
     x39 x46 5.769547391836667e-05
     x39 c_u_x77_ 1
     x40 x46 0.041261505026258964
     x40 c_u_x78_ 1
     x41 x46 0.0057400516945423277
     x41 c_u_x78_ 1
     x42 x46 0.00079852136840500383
     x42 c_u_x78_ 1
     x43 x46 0.00011108547618232565
     x43 c_u_x78_ 1
     x44 x46 0.023057402457480582
     x44 c_u_x79_ 1
     x45 x46 0.0032076067502525034
     x45 c_u_x79_ 1
RHS
     RHS c_e_x47_ 1
     RHS c_e_x48_ 1
     RHS c_e_x49_ 1
     RHS c_e_x50_ 0
     RHS c_u_x51_ 0
     RHS c_e_x52_ 0
     RHS c_u_x53_ 0
     RHS c_e_x54_ 0
     RHS c_u_x55_ 0
     RHS c_e_x56_ 0
     RHS c_u_x57_ 0
     RHS c_e_x58_ 0
     RHS c_u_x59_ 0
     RHS c_e_x60_ 0
     RHS c_u_x61_ 0
     RHS c_e_x62_ 0
     RHS c_u_x63_ 0
     RHS c_e_x64_ 0
     RHS c_u_x65_ 0
     RHS c_e_x66_ 0
     RHS c_u_x67_ 0
     RHS c_e_x68_ 0
     RHS c_u_x69_ 0
     RHS c_e_x70_ 0
     RHS c_u_x71_ 0
     RHS c_e_x72_ 0
     RHS c_u_x73_ 0
     RHS c_e_x74_ 0
     RHS c_u_x75_ 0
     RHS c_u_x76_ 0
     RHS c_u_x77_ 0
     RHS c_u_x78_ 0
     RHS c_u_x79_ 0
BOUNDS
 BV BOUND x1
 BV BOUND x2
 BV BOUND x3
 BV BOUND x4
 BV BOUND x5
 BV BOUND x6
 BV BOUND x7
 BV BOUND x8
 BV BOUND x9
 BV BOUND x10
 BV BOUND x11
 BV BOUND x12
 BV BOUND x13
 BV BOUND x14
 BV BOUND x15
 BV BOUND x16
 BV BOUND x17
 BV BOUND x18
 BV BOUND x19
 BV BOUND x20
 BV BOUND x21
 BV BOUND x22
 LO BOUND x23 0
 UP BOUND x23 1
 LO BOUND x24 0
 UP BOUND x24 1
 LO BOUND x25 0
 UP BOUND x25 1
 LO BOUND x26 0
 UP BOUND x26 1
 LO BOUND x27 0
 UP BOUND x27 1
 LO BOUND x28 0
 UP BOUND x28 1
 LO BOUND x29 0
 UP BOUND x29 1
 LO BOUND x30 0
 UP BOUND x30 1
 LO BOUND x31 0
 UP BOUND x31 1
 LO BOUND x32 0
 UP BOUND x32 1
 LO BOUND x33 0
 UP BOUND x33 1
 LO BOUND x34 0
 UP BOUND x34 1
 LO BOUND x35 0
 UP BOUND x35 1
 LO BOUND x36 0
 UP BOUND x36 1
 LO BOUND x37 0
 UP BOUND x37 1
 LO BOUND x38 0
 UP BOUND x38 1
 LO BOUND x39 0
 UP BOUND x39 1
 LO BOUND x40 0
 UP BOUND x40 1
 LO BOUND x41 0
 UP BOUND x41 1
 LO BOUND x42 0
 UP BOUND x42 1
 LO BOUND x43 0
 UP BOUND x43 1
 LO BOUND x44 0
 UP BOUND x44 1
 LO BOUND x45 0
 UP BOUND x45 1
ENDATA

* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x69
 E  c_e_x70_
 E  c_e_x71_
 E  c_e_x72_
 L  c_u_x73_
 E  c_e_x74_
 L  c_u_x75_
 E  c_e_x76_
 L  c_u_x77_
 E  c_e_x78_
 L  c_u_x79_
 E  c_e_x80_
 L  c_u_x81_
 E  c_e_x82_
 L  c_u_x83_
 E  c_e_x84_
 L  c_u_x85_
 E  c_e_x86_
 L  c_u_x87_
 E  c_e_x88_
 L  c_u_x89_
 E  c_e_x90_
 L  c_u_x91_
 E  c_e_x92_
 L  c_u_x93_
 E  c_e_x94_
 L  c_u_x95_
 E  c_e_x96_
 L  c_u_x97_
 E  c_e_x98_
 L  c_u_x99_
 L  c_u_x100_
 L  c_u_x101_
 L  c_u_x102_
 L  c_u_x103_
 L  c_u_x104_
COLUMNS
     x1 c_e_x72_ -1
     x1 c_u_x101_ -1
     x2 c_e_x74_ -1
     x2 c_u_x100_ -1
     x3 c_e_x74_ -1
     x3 c_u_x103_ -1
     x3 c_u_x104_ -1
     x4 c_e_x76_ -1
     x4 c_u_x100_ -1
     x5 c_e_x76_ -1
     x5 c_u_x102_ -1
     x6 c_e_x78_ -1
     x6 c_u_x100_ -1
     x7 c_e_x78_ -1
     x7 c_u_x102_ -1
     x8 c_e_x80_ -1
     x8 c_u_x101_ -1
     x9 c_e_x82_ -1
     x9 c_u_x103_ -1
     x10 c_e_x82_ -1
     x10 c_u_x103_ -1
     x10 c_u_x104_ -1
     x11 c_e_x84_ -1
     x11 c_u_x102_ -1
     x12 x69 0.049279958752523612
     x12 c_e_x84_ -1
     x12 c_u_x103_ -1
     x13 c_e_x84_ -1
     x13 c_u_x103_ -1
     x14 c_e_x84_ -1
     x14 c_u_x103_ -1
     x14 c_u_x104_ -1
     x15 c_e_x86_ -1
     x15 c_u_x102_ -1
     x16 c_e_x86_ -1
     x16 c_u_x103_ -1
     x17 c_e_x86_ -1
     x17 c_u_x103_ -1
     x17 c_u_x104_ -1
     x18 c_e_x88_ -1
     x18 c_u_x102_ -1
     x19 c_e_x90_ -1
     x19 c_u_x100_ -1
     x20 c_e_x90_ -1
     x20 c_u_x102_ -1
     x21 c_e_x92_ -1
     x21 c_u_x100_ -1
     x22 c_e_x92_ -1
     x22 c_u_x103_ -1
     x22 c_u_x104_ -1
     x23 c_e_x94_ -1
     x23 c_u_x100_ -1
     x24 c_e_x94_ -1
     x24 c_u_x101_ -1
     x25 c_e_x94_ -1
     x25 c_u_x103_ -1
     x25 c_u_x104_ -1
     x26 c_e_x96_ -1
     x26 c_u_x102_ -1
     x27 x69 0.018523746306311886
     x27 c_e_x98_ -1
     x28 c_e_x98_ -1
     x28 c_u_x100_ -1
     x29 x69 -0.21886128338344915
     x29 c_e_x70_ 1
     x29 c_u_x73_ -1
     x29 c_u_x75_ -1
     x29 c_u_x77_ -1
     x29 c_u_x79_ -1
     x30 x69 -0.24917994393308793
     x30 c_e_x70_ 1
     x30 c_u_x81_ -1
     x30 c_u_x83_ -1
     x30 c_u_x85_ -1
     x30 c_u_x87_ -1
     x31 x69 -0.21886128338344915
     x31 c_e_x71_ 1
     x31 c_u_x89_ -1
     x31 c_u_x91_ -1
     x31 c_u_x93_ -1
     x31 c_u_x95_ -1
     x32 x69 -0.094325425890406961
     x32 c_e_x71_ 1
     x32 c_u_x97_ -1
     x32 c_u_x99_ -1
     x33 c_e_x72_ 1
     x33 c_u_x73_ 1
     x34 c_e_x74_ 1
     x34 c_u_x75_ 1
     x35 c_e_x76_ 1
     x35 c_u_x77_ 1
     x36 c_e_x78_ 1
     x36 c_u_x79_ 1
     x37 c_e_x80_ 1
     x37 c_u_x81_ 1
     x38 c_e_x82_ 1
     x38 c_u_x83_ 1
     x39 c_e_x84_ 1
     x39 c_u_x85_ 1
     x40 c_e_x86_ 1
     x40 c_u_x87_ 1
     x41 c_e_x88_ 1
     x41 c_u_x89_ 1
     x42 c_e_x90_ 1
     x42 c_u_x91_ 1
     x43 c_e_x92_ 1
     x43 c_u_x93_ 1
     x44 c_e_x94_ 1
     x44 c_u_x95_ 1
     x45 c_e_x96_ 1
     x45 c_u_x97_ 1
     x46 c_e_x98_ 1
     x46 c_u_x99_ 1
     x47 x69 0.029470513110872017
     x47 c_u_x100_ 1
     x48 x69 0.0081071535207305114
     x48 c_u_x100_ 1
     x49 x69 0.0022302271413267676
     x49 c_u_x100_ 1
     x50 x69 0.00061352151395578614
     x50 c_u_x100_ 1
     x51 x69 0.00016877592470813241
     x51 c_u_x100_ 1
     x52 x69 4.6429199487107137e-05
     x52 c_u_x100_ 1
     x53 x69 0.028110558044677408
     x53 c_u_x101_ 1
     x54 x69 0.0077330384022914114
     x54 c_u_x101_ 1
     x55 x69 0.0073181986843452763
     x55 c_u_x102_ 1
     x56 x69 0.0020131906087277373
     x56 c_u_x102_ 1
     x57 x69 0.00055381612359601499
     x57 c_u_x102_ 1
     x58 x69 0.00015235134588112718
     x58 c_u_x102_ 1
     x59 x69 0.12567598411819902
     x59 c_u_x103_ 1
     x60 x69 0.034572675856778833
     x60 c_u_x103_ 1
     x61 x69 0.0095107265265075569
     x61 c_u_x103_ 1
     x62 x69 0.0026163412816737112
     x62 c_u_x103_ 1
     x63 x69 0.0007197390949168302
     x63 c_u_x103_ 1
     x64 x69 0.046715588901259347
     x64 c_u_x104_ 1
     x65 x69 0.012851165828331838
     x65 c_u_x104_ 1
     x66 x69 0.0035352752053786443
     x66 c_u_x104_ 1
     x67 x69 0.00097253206010394745
     x67 c_u_x104_ 1
     x68 x69 0.00026753747671214934
     x68 c_u_x104_ 1
RHS
     RHS c_e_x70_ 1
     RHS c_e_x71_ 1
     RHS c_e_x72_ 0
     RHS c_u_x73_ 0
     RHS c_e_x74_ 0
     RHS c_u_x75_ 0
     RHS c_e_x76_ 0
     RHS c_u_x77_ 0
     RHS c_e_x78_ 0
     RHS c_u_x79_ 0
     RHS c_e_x80_ 0
     RHS c_u_x81_ 0
     RHS c_e_x82_ 0
     RHS c_u_x83_ 0
     RHS c_e_x84_ 0
     RHS c_u_x85_ 0
     RHS c_e_x86_ 0
     RHS c_u_x87_ 0
     RHS c_e_x88_ 0
     RHS c_u_x89_ 0
     RHS c_e_x90_ 0
     RHS c_u_x91_ 0
     RHS c_e_x92_ 0
     RHS c_u_x93_ 0
     RHS c_e_x94_ 0
     RHS c_u_x95_ 0
     RHS c_e_x96_ 0
     RHS c_u_x97_ 0
     RHS c_e_x98_ 0
     RHS c_u_x99_ 0
     RHS c_u_x100_ 0
     RHS c_u_x101_ 0
     RHS c_u_x102_ 0
     RHS c_u_x103_ 0
     RHS c_u_x104_ 0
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
 BV BOUND x23
 BV BOUND x24
 BV BOUND x25
 BV BOUND x26
 BV BOUND x27
 BV BOUND x28
 BV BOUND x29
 BV BOUND x30
 BV BOUND x31
 BV BOUND x32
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
 LO BOUND x46 0
 UP BOUND x46 1
 LO BOUND x47 0
 UP BOUND x47 1
 LO BOUND x48 0
 UP BOUND x48 1
 LO BOUND x49 0
 UP BOUND x49 1
 LO BOUND x50 0
 UP BOUND x50 1
 LO BOUND x51 0
 UP BOUND x51 1
 LO BOUND x52 0
 UP BOUND x52 1
 LO BOUND x53 0
 UP BOUND x53 1
 LO BOUND x54 0
 UP BOUND x54 1
 LO BOUND x55 0
 UP BOUND x55 1
 LO BOUND x56 0
 UP BOUND x56 1
 LO BOUND x57 0
 UP BOUND x57 1
 LO BOUND x58 0
 UP BOUND x58 1
 LO BOUND x59 0
 UP BOUND x59 1
 LO BOUND x60 0
 UP BOUND x60 1
 LO BOUND x61 0
 UP BOUND x61 1
 LO BOUND x62 0
 UP BOUND x62 1
 LO BOUND x63 0
 UP BOUND x63 1
 LO BOUND x64 0
 UP BOUND x64 1
 LO BOUND x65 0
 UP BOUND x65 1
 LO BOUND x66 0
 UP BOUND x66 1
 LO BOUND x67 0
 UP BOUND x67 1
 LO BOUND x68 0
 UP BOUND x68 1
ENDATA

* Source:     Pyomo MPS Writer
* Format:     Free MPS
*
NAME searchopt_joint
OBJSENSE
 MAX
ROWS
 N  x20
 E  c_e_x21_
 E  c_e_x22_
 L  c_u_x23_
 E  c_e_x24_
 L  c_u_x25_
 E  c_e_x26_
 L  c_u_x27_
 E  c_e_x28_
 L  c_u_x29_
 E  c_e_x30_
 L  c_u_x31_
 E  c_e_x32_
 L  c_u_x33_
 L  c_u_x34_
COLUMNS
     x1 c_e_x22_ -1
     x1 c_u_x34_ -1
     x2 c_e_x24_ -1
     x2 c_u_x34_ -1
     x3 x20 0.029042522947508226
     x3 c_e_x26_ -1
     x4 x20 0.029042522947508226
     x4 c_e_x26_ -1
     x5 c_e_x28_ -1
     x5 c_u_x34_ -1
     x6 c_e_x30_ -1
     x6 c_u_x34_ -1
     x7 x20 0.029042522947508226
     x7 c_e_x32_ -1
     x8 x20 0.070813507969950437
     x8 c_e_x32_ -1
     x9 x20 0.029042522947508226
     x9 c_e_x32_ -1
     x10 c_e_x21_ 1
     x10 c_u_x23_ -1
     x10 c_u_x25_ -1
     x10 c_u_x27_ -1
     x11 c_e_x21_ 1
     x11 c_u_x29_ -1
     x11 c_u_x31_ -1
     x11 c_u_x33_ -1
     x12 c_e_x22_ 1
     x12 c_u_x23_ 1
     x13 c_e_x24_ 1
     x13 c_u_x25_ 1
     x14 c_e_x26_ 1
     x14 c_u_x27_ 1
     x15 c_e_x28_ 1
     x15 c_u_x29_ 1
     x16 c_e_x30_ 1
     x16 c_u_x31_ 1
     x17 c_e_x32_ 1
     x17 c_u_x33_ 1
     x18 x20 0.0092855309371929397
     x18 c_u_x34_ 1
     x19 x20 0.0018440577557243334
     x19 c_u_x34_ 1
RHS
     RHS c_e_x21_ 1
     RHS c_e_x22_ 0
     RHS c_u_x23_ 0
     RHS c_e_x24_ 0
     RHS c_u_x25_ 0
     RHS c_e_x26_ 0
     RHS c_u_x27_ 0
     RHS c_e_x28_ 0
     RHS c_u_x29_ 0
     RHS c_e_x30_ 0
     RHS c_u_x31_ 0
     RHS c_e_x32_ 0
     RHS c_u_x33_ 0
     RHS c_u_x34_ 0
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
 LO BOUND x12 0
 UP BOUND x12 1
 LO BOUND x13 0
 UP BOUND x13 1
 LO BOUND x14 0
 UP BOUND x14 1
 LO BOUND x15 0
 UP BOUND x15 1
 LO BOUND x16 0
 UP BOUND x16 1
 LO BOUND x17 0
 UP BOUND x17 1
 LO BOUND x18 0
 UP BOUND x18 1
 LO BOUND x19 0
 UP BOUND x19 1
ENDATA

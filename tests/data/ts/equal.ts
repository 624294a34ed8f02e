# A tiny equal-length problem
@problemName Tiny
@timeStamps false
@missing false
@univariate false
@dimensions 2
@equalLength true
@seriesLength 3
@classLabel true up down
@data
1.0,2.0,3.0:3.0,2.0,1.0:up
3.0,2.0,1.0:1.0,2.0,3.0:down
0.5,1.5,2.5:2.5,1.5,0.5:up

@problemName TinyUnequal
@timeStamps false
@missing true
@univariate true
@equalLength false
@classLabel true 1 2
@data
1,2,3,4:1
5,?,7:2

@problemName Bad
@dimensions 1
@classLabel true a b
@data
1,x,3:a

@problemName Bad
@dimensions 1
@classLabel true a b
@data
1,2,3:c

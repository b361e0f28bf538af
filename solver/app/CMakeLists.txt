# cgcm command line

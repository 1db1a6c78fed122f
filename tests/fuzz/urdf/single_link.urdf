<?xml version="1.0"?>
<!-- One link and no joint. -->
<robot name="alone"><link name="base"/></robot>

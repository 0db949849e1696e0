// layer fluid

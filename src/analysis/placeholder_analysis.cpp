// layer analysis

// layer sim

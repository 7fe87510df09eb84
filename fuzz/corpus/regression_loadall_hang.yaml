ma·-h imir
#  : xÇ}
, ÿÿÿÿÿÿÿ
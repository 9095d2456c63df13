for off in 0.04 0.06; do for sh in 0.05 0.08; do for lat in 0.0 -0.03; do
python /tmp/h7/tune.py tuna_fish_can 0,1,2 1 8 "{\"precision\": {\"from_above\": true, \"shift\": $sh, \"lateral\": $lat, \"offset\": $off}}" | grep SUMMARY
done; done; done

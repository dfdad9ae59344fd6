float3 eval(float3 wi, float3 wo)
{
    return float3(kd, kd, kd) * wi.z;
}

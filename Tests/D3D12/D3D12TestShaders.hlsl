// The D3D12 test device's helpers (not passes of the library): every sample of a multisampled
// image written from a buffer, or read into one, which D3D12's copies cannot do. Compiled to DXBC
// at build time by the same compiler as the library's shaders (Tests/CMakeLists.txt).
cbuffer Size : register(b0) {
    uint width;
    uint height;
    uint samples;
    uint unused;
};
StructuredBuffer<float> sampleValues : register(t0);
Texture2DMS<float4> image : register(t1);
RWStructuredBuffer<float4> readBack : register(u0);

float4 FullScreen(uint id : SV_VertexID) : SV_Position {
    float2 p = float2((id << 1) & 2, id & 2);
    return float4(p * 2.0 - 1.0, 0.0, 1.0);
}

// Runs once per sample (it reads SV_SampleIndex).
float4 WriteSample(float4 position : SV_Position, uint s : SV_SampleIndex) : SV_Target {
    uint2 p = uint2(position.xy);
    return float4(sampleValues[(p.y * width + p.x) * samples + s], 0.0, 0.0, 1.0);
}

[numthreads(8, 8, 1)]
void ReadSamples(uint3 id : SV_DispatchThreadID) {
    if (id.x >= width || id.y >= height) return;
    for (uint s = 0; s < samples; ++s)
        readBack[(id.y * width + id.x) * samples + s] = image.Load(int2(id.xy), s);
}

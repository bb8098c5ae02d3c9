#pragma once
// Key codes the shortcuts test with ImGui::IsKeyPressed. ImGui 1.86 indexes io.KeysDown by
// the platform's codes; these are GLFW's (letters and digits are their ASCII upper case), so
// the GLFW backend and the headless input (tests) fill the same slots.
namespace fieldlens::view::keys {

inline constexpr int kSpace = 32;
inline constexpr int kMinus = 45;
inline constexpr int kLeftBracket = 91;   // [
inline constexpr int kRightBracket = 93;  // ]
inline constexpr int kDigit0 = 48;  // '0'..'9' = 48..57
inline constexpr int kRight = 262;
inline constexpr int kLeft = 263;
inline constexpr int kDown = 264;
inline constexpr int kUp = 265;
inline constexpr int kPageUp = 266;
inline constexpr int kPageDown = 267;
inline constexpr int kHome = 268;
inline constexpr int kEnd = 269;
inline constexpr int kEscape = 256;
inline constexpr int kEnter = 257;
inline constexpr int kTab = 258;
inline constexpr int kBackspace = 259;
inline constexpr int kInsert = 260;
inline constexpr int kDelete = 261;
inline constexpr int kF1 = 290;  // F2..F10 follow: kF1 + 1 .. kF1 + 9
constexpr int function_key(int n) { return kF1 + n - 1; }
inline constexpr int kF11 = 300;
constexpr int letter(char upper) { return static_cast<int>(upper); }  // 'A'..'Z'

}  // namespace fieldlens::view::keys
